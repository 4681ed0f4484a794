#pragma once
// One simulated system: the lattice plus the modules that plug into its time loop
// (immersed bodies, particles). Knows nothing about files or rendering; it answers
// snapshot requests and reports its health. Lattice units throughout.
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "io/case_spec.hpp"
#include "io/units.hpp"
#include "lattice/lattice.hpp"
#include "sim/module.hpp"
#include "sim/snapshot.hpp"

namespace thermosed {

struct HealthReport {
  bool ok = true;
  std::string message;  // where and why, when not ok
  double max_mach = 0.0;
};

class Simulation {
 public:
  Simulation(const CaseSpec& spec, const LatticeSetup& setup,
             std::vector<std::unique_ptr<SimulationModule>> modules = {});

  void step();
  long stepsDone() const { return lattice_->stepsDone(); }
  double time() const { return static_cast<double>(stepsDone()) * setup_.dt; }

  // Fills only what `request` asks for (vorticity is computed only when asked). The
  // field buffers of a snapshot that nobody holds any more are refilled in place.
  std::shared_ptr<Snapshot> snapshot(const SnapshotRequest& request) const;
  // Named diagnostics of the whole system (flow, heat, every module).
  std::map<std::string, double> diagnostics() const;
  // Non-finite values or lattice Mach above `max_mach`: where it happened and the probable cause.
  HealthReport checkHealth(double max_mach) const;
  // Largest relative change of velocity (and temperature) since the previous call (steady-state test).
  double relativeChangeSinceLastCall();

  const Lattice& lattice() const { return *lattice_; }
  Lattice& lattice() { return *lattice_; }
  const LatticeSetup& setup() const { return setup_; }
  const std::vector<std::unique_ptr<SimulationModule>>& modules() const { return modules_; }

 private:
  std::map<std::string, double> diagnosticsFrom(const MacroFields& m) const;
  std::shared_ptr<Snapshot> reusableSnapshot() const;

  CaseSpec spec_;
  LatticeSetup setup_;
  std::vector<std::unique_ptr<SimulationModule>> modules_;
  std::unique_ptr<Lattice> lattice_;
  mutable std::vector<std::vector<Eigen::Vector2d>> trajectories_;
  // Snapshots whose last holder let go come back here to be refilled: fresh field
  // buffers cost page faults and zero-filling (a 1024^2 snapshot took 21 ms, 8 ms reused).
  // Shared with the snapshots' deleters, which may run on another thread after we are gone.
  struct SnapshotPool {
    std::mutex mutex;
    std::vector<std::unique_ptr<Snapshot>> free;
  };
  std::shared_ptr<SnapshotPool> pool_ = std::make_shared<SnapshotPool>();
  MacroFields previous_;
};

}  // namespace thermosed
