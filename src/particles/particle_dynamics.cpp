#include "particles/particle_dynamics.hpp"

#include <numbers>

#include "util/byte_stream.hpp"

namespace thermosed::particles {

void ParticleDynamics::afterStep(StepContext& context) {
  motion_.advance(context.bodies);
  bodies_ = &context.bodies;
}

void ParticleDynamics::diagnostics(const Lattice& lattice, std::map<std::string, double>& out) const {
  (void)lattice;
  if (!bodies_) return;
  const BodyState& b = *bodies_;
  long n = 0;
  double ke = 0.0, y = 0.0, vy = 0.0, heat = 0.0;
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (b.motion[i] != BodyMotion::Free) continue;
    const double R = b.radius[i], m = b.density[i] * std::numbers::pi * R * R;
    // Translational and rotational kinetic energy per unit depth, I = m R^2 / 2 [lattice].
    ke += 0.5 * m * b.velocity[i].squaredNorm() + 0.25 * m * R * R * b.angular_velocity[i] * b.angular_velocity[i];
    y += b.position[i].y();
    vy += b.velocity[i].y();
    heat += b.heat_rate[i];
    ++n;
  }
  out["particles.count"] = static_cast<double>(n);
  if (n == 0) return;
  out["particles.kinetic_energy"] = ke;
  out["particles.mean_height"] = y / n;
  out["particles.mean_settling_velocity"] = -vy / n;
  out["particles.heat_rate"] = heat;
  out["particles.contacts"] = motion_.lastReport().contacts;
  out["particles.max_overlap"] = motion_.lastReport().max_overlap_fraction;
  out["particles.substeps"] = motion_.substeps();
}

void ParticleDynamics::saveState(ByteWriter& out) const {
  out.beginSection("particle_dynamics", 1);
  motion_.save(out);
}

void ParticleDynamics::loadState(ByteReader& in) {
  in.expectSection("particle_dynamics", 1);
  motion_.load(in);
}

}  // namespace thermosed::particles
