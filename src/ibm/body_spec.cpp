#include "ibm/body_spec.hpp"

#include <stdexcept>

namespace thermosed::ibm {

std::string thermalConditionName(ThermalCondition c) {
  switch (c) {
    case ThermalCondition::None: return "none";
    case ThermalCondition::Dirichlet: return "dirichlet";
    case ThermalCondition::Neumann: return "neumann";
  }
  return "?";
}

void validateBodySpec(const BodySpec& s) {
  const std::string who = "body '" + s.name + "': ";
  if (!(s.diameter > 0.0)) throw std::runtime_error(who + "diameter must be positive");
  if (!(s.marker_spacing > 0.0)) throw std::runtime_error(who + "marker_spacing must be positive");
  if (s.forcing_iterations < 1 || s.thermal_iterations < 1)
    throw std::runtime_error(who + "forcing_iterations and thermal_iterations must be >= 1");
  if (!(s.probe_spacing > 0.0)) throw std::runtime_error(who + "probe_spacing must be positive");
  if (s.thermal == ThermalCondition::Neumann && s.neumann_scheme == NeumannScheme::FluxJump &&
      s.probeOffset() + 2.0 * s.probe_spacing >= s.radius() && !s.fluid_inside)
    throw std::runtime_error(who + "the interior Neumann probes (probe_offset + 2 probe_spacing) must lie inside the body");
}

}  // namespace thermosed::ibm
