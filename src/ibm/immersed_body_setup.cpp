#include "ibm/immersed_body_setup.hpp"

#include <stdexcept>

namespace thermosed::ibm {

std::vector<ImmersedBody> addImmersedBodies(std::vector<BodySpec> specs, const LatticeConfig& config,
                                            BodyState& state) {
  std::vector<ImmersedBody> out;
  for (std::size_t i = 0; i < specs.size(); ++i) {
    BodySpec& s = specs[i];
    if (s.name.empty()) s.name = "body" + std::to_string(i);
    if (s.heat_flux_dimensionless)
      s.heat_flux = *s.heat_flux_dimensionless * (config.tau_g - 0.5) / 3.0 / s.diameter;  // q = k/D, alpha = k
    if (s.reference_velocity == 0.0) {
      // Default U_inf for Cd and Cl: the inlet's velocity (the mean, 2/3 of the peak, if parabolic).
      for (Side side : kAllSides) {
        const FlowBoundary& fb = config.boundaries.flowAt(side);
        if (fb.kind != FlowBoundaryKind::VelocityInlet) continue;
        s.reference_velocity = fb.velocity.norm() * (fb.parabolic ? 2.0 / 3.0 : 1.0);
        break;
      }
    }
    validateBodySpec(s);
    if (s.thermal != ThermalCondition::None && !config.thermal)
      throw std::runtime_error("body '" + s.name + "' has a thermal condition but the case has no [heat]");
    BodyInit init;
    init.name = s.name;
    init.position = s.position;
    init.velocity = s.velocity;
    init.angular_velocity = s.angular_velocity;
    init.radius = s.radius();
    init.motion = s.moves() || s.rotates() ? BodyMotion::Prescribed : BodyMotion::Fixed;
    init.thermal = s.thermal;
    init.temperature = s.temperature;
    init.heat_flux = s.heat_flux;
    const std::size_t index = state.add(init);
    out.push_back({state.id[index], s.numerics()});
  }
  return out;
}

}  // namespace thermosed::ibm
