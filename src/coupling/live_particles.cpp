#include "coupling/live_particles.hpp"

#include <regex>

#include "coupling/features.hpp"
#include "particles/particle_case_table.hpp"
#include "particles/particle_dynamics.hpp"

namespace thermosed {

namespace {

particles::ParticleDynamics* dynamicsOf(const std::vector<std::unique_ptr<SimulationModule>>& modules) {
  for (const auto& m : modules)
    if (auto* d = dynamic_cast<particles::ParticleDynamics*>(m.get())) return d;
  return nullptr;
}

}  // namespace

bool isLiveParticleKey(const std::string& key) {
  static const std::regex thermal(
      R"(^(particles|particle\[\d+\]|particles\.(array|random)\[\d+\])\.(thermal|temperature|heat_flux|heat_flux_dimensionless)$)");
  return key.rfind("contact.", 0) == 0 || std::regex_match(key, thermal);
}

std::string particleRebuildReason(const CaseSpec& now, const CaseSpec& next) {
  const auto* a = now.extensions.find<particles::ParticleList>();
  const auto* b = next.extensions.find<particles::ParticleList>();
  const std::size_t na = a ? a->particles.size() : 0, nb = b ? b->particles.size() : 0;
  if (na != nb) return "the particle count";
  for (std::size_t i = 0; i < na; ++i)
    if ((a->particles[i].thermal == ThermalCondition::None) != (b->particles[i].thermal == ThermalCondition::None))
      return "a particle's thermal condition to or from \"none\"";
  return {};
}

void applyParticleEdit(Simulation& sim, const CaseSpec& spec, const LatticeSetup& setup) {
  SimulationParts parts;
  for (const Feature& f : features())
    if (f.build) f.build(spec, setup, parts);
  const BodyState& fresh = parts.bodies;
  long first = -1;
  for (std::size_t i = 0; i < fresh.size() && first < 0; ++i)
    if (fresh.motion[i] == BodyMotion::Free) first = static_cast<long>(i);
  BodyState& state = sim.bodies();
  for (std::size_t i = 0; i < state.size() && first >= 0; ++i) {
    if (state.motion[i] != BodyMotion::Free) continue;
    const long j = fresh.indexOf(state.id[i]);
    const auto k = static_cast<std::size_t>(j >= 0 && fresh.motion[static_cast<std::size_t>(j)] == BodyMotion::Free ? j : first);
    state.thermal[i] = fresh.thermal[k];
    state.temperature[i] = fresh.temperature[k];
    state.heat_flux[i] = fresh.heat_flux[k];
  }
  particles::ParticleDynamics* running = dynamicsOf(sim.modules());
  const particles::ParticleDynamics* built = dynamicsOf(parts.modules);
  if (running && built) running->setConfig(built->config());
}

void refreshHeatFluxes(Simulation& sim, const CaseSpec& spec, const LatticeSetup& setup) {
  SimulationParts parts;
  for (const Feature& f : features())
    if (f.build) f.build(spec, setup, parts);
  const BodyState& fresh = parts.bodies;
  long first_free = -1;
  for (std::size_t i = 0; i < fresh.size() && first_free < 0; ++i)
    if (fresh.motion[i] == BodyMotion::Free) first_free = static_cast<long>(i);
  BodyState& state = sim.bodies();
  for (std::size_t i = 0; i < state.size(); ++i) {
    long j = fresh.indexOf(state.id[i]);
    if (j < 0 && state.motion[i] == BodyMotion::Free) j = first_free;
    if (j >= 0) state.heat_flux[i] = fresh.heat_flux[static_cast<std::size_t>(j)];
  }
}

}  // namespace thermosed
