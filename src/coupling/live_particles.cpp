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

// What `spec` builds now (the bodies and modules, not the lattice), and its first free body
// (a particle added by a click takes its values), -1 if none.
struct FreshBuild {
  SimulationParts parts;
  long first_free = -1;
};

FreshBuild buildFresh(const CaseSpec& spec, const LatticeSetup& setup) {
  FreshBuild b;
  for (const Feature& f : features())
    if (f.build) f.build(spec, setup, b.parts);
  for (std::size_t i = 0; i < b.parts.bodies.size() && b.first_free < 0; ++i)
    if (b.parts.bodies.motion[i] == BodyMotion::Free) b.first_free = static_cast<long>(i);
  return b;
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
  const FreshBuild built_now = buildFresh(spec, setup);
  const SimulationParts& parts = built_now.parts;
  const BodyState& fresh = parts.bodies;
  const long first = built_now.first_free;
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
  const FreshBuild built_now = buildFresh(spec, setup);
  const BodyState& fresh = built_now.parts.bodies;
  const long first_free = built_now.first_free;
  BodyState& state = sim.bodies();
  for (std::size_t i = 0; i < state.size(); ++i) {
    long j = fresh.indexOf(state.id[i]);
    if (j < 0 && state.motion[i] == BodyMotion::Free) j = first_free;
    if (j >= 0) state.heat_flux[i] = fresh.heat_flux[static_cast<std::size_t>(j)];
  }
}

}  // namespace thermosed
