#pragma once
// The time-loop module that moves free particles: after the immersed boundary has written
// each body's hydrodynamic force and torque into the BodyState (afterStep of the module
// before it), it advances the free discs with ParticleMotion (net weight, frozen loads,
// sub-cycled contacts). Its time is reported as "contacts". An overlap beyond the bound is
// a failure() that stops the run (exit status 3) with the ids and the step.
#include <map>
#include <string>

#include "particles/particle_motion.hpp"
#include "sim/module.hpp"

namespace thermosed::particles {

class ParticleDynamics final : public SimulationModule {
 public:
  explicit ParticleDynamics(const ParticleMotionConfig& config) : motion_(config), config_(config) {}

  std::string name() const override { return "contacts"; }
  void beforeCollision(StepContext& context) override { (void)context; }
  void afterStep(StepContext& context) override;
  // particles.count, .kinetic_energy, .mean_height, .mean_settling_velocity (-<v_y>),
  // .heat_rate (sum given to the fluid), .contacts, .max_overlap (fraction of a radius), .substeps.
  void diagnostics(const Lattice& lattice, std::map<std::string, double>& out) const override;
  std::string failure() const override { return motion_.violation(); }
  void saveState(ByteWriter& out) const override;
  void loadState(ByteReader& in) override;

  const ParticleMotion& motion() const { return motion_; }
  const ParticleMotionConfig& config() const { return config_; }
  // New contact law, walls and sub-stepping between two steps (a live edit of [contact]);
  // the step count, the overlap record and the tangential springs carry on.
  void setConfig(const ParticleMotionConfig& config) {
    config_ = config;
    motion_.setConfig(config);
  }

 private:
  ParticleMotion motion_;
  ParticleMotionConfig config_;
  const BodyState* bodies_ = nullptr;  // the state of the last step, for diagnostics
};

}  // namespace thermosed::particles
