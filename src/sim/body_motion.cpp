#include "sim/body_motion.hpp"

namespace thermosed {

void advancePrescribedMotion(BodyState& bodies, double dt) {
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    if (bodies.motion[i] != BodyMotion::Prescribed) continue;
    bodies.position[i] += bodies.velocity[i] * dt;
    bodies.angle[i] += bodies.angular_velocity[i] * dt;
  }
}

}  // namespace thermosed
