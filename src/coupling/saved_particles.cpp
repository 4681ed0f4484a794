#include "coupling/saved_particles.hpp"

#include <toml++/toml.h>

#include <sstream>
#include <stdexcept>

#include "ibm/body_case_table.hpp"
#include "particles/particle_case_table.hpp"

namespace thermosed {

namespace {

toml::array pair(const Eigen::Vector2d& v) { return toml::array{v.x(), v.y()}; }

std::string formatted(const toml::table& root) {
  std::ostringstream out;
  out << toml::toml_formatter(root) << "\n";
  return out.str();
}

toml::table particleTable(const particles::ParticleSpec& p, const Eigen::Vector2d& position_nodes,
                          const Eigen::Vector2d& velocity, double angular_velocity, double unit) {
  toml::table t;
  t.insert("position", pair(position_nodes * unit));
  t.insert("diameter", p.diameter * unit);
  t.insert("density_ratio", p.density_ratio);
  t.insert("thermal", thermalConditionName(p.thermal));
  if (p.thermal == ThermalCondition::Dirichlet) t.insert("temperature", p.temperature);
  if (p.heat_flux_dimensionless)
    t.insert("heat_flux_dimensionless", *p.heat_flux_dimensionless);
  else if (p.heat_flux)
    t.insert("heat_flux", *p.heat_flux);
  t.insert("velocity", pair(velocity));
  t.insert("angular_velocity", angular_velocity);
  return t;
}

}  // namespace

std::string caseTextWithParticles(const std::string& text, const CaseSpec& spec,
                                  const std::vector<Eigen::Vector2d>& added, const std::set<int>& removed_ids) {
  toml::table root;
  try {
    root = toml::parse(text);
  } catch (const toml::parse_error& e) {
    throw std::runtime_error(std::string("the case text is not TOML: ") + std::string(e.description()));
  }
  const auto* bodies = spec.extensions.find<ibm::BodyList>();
  const int body_count = bodies ? static_cast<int>(bodies->bodies.size()) : 0;
  if (toml::array* arr = root["body"].as_array(); arr && body_count > 0)
    for (int k = body_count - 1; k >= 0; --k)
      if (removed_ids.count(k) && static_cast<std::size_t>(k) < arr->size()) arr->erase(arr->begin() + k);

  const auto* list = spec.extensions.find<particles::ParticleList>();
  if (!list || list->particles.empty()) {
    if (!added.empty()) throw std::runtime_error("the case has no particle to copy for the added ones");
    return formatted(root);
  }
  // Lengths in metres with domain.dx (node i at i dx), else nodes; velocities stay in the
  // case's units, as the spec holds them.
  const double unit = spec.dx > 0.0 ? spec.dx : 1.0;
  toml::array particles;
  for (std::size_t k = 0; k < list->particles.size(); ++k) {
    if (removed_ids.count(body_count + static_cast<int>(k))) continue;
    const particles::ParticleSpec& p = list->particles[k];
    particles.push_back(particleTable(p, p.position, p.velocity, p.angular_velocity, unit));
  }
  for (const Eigen::Vector2d& at : added)
    particles.push_back(particleTable(list->particles.front(), at, Eigen::Vector2d::Zero(), 0.0, unit));
  if (toml::table* group = root["particles"].as_table()) {
    group->erase("array");
    group->erase("random");
  }
  root.erase("particle");
  if (!particles.empty()) root.insert("particle", std::move(particles));
  return formatted(root);
}

}  // namespace thermosed
