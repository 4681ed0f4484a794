#pragma once
// A part of the physics that plugs into the time loop beside the lattice
// (immersed bodies, particles). The loop calls, every step:
//   beforeCollision(lattice)  -> fill the lattice's force / heat-source fields
//   lattice.advance(1)
//   afterStep(lattice)        -> clear what it spread, move bodies, update diagnostics
// Lattice units throughout.
#include <map>
#include <string>

#include "lattice/lattice.hpp"
#include "sim/snapshot.hpp"

namespace thermosed {

class SimulationModule {
 public:
  virtual ~SimulationModule() = default;
  virtual std::string name() const = 0;
  // Which optional lattice fields this module needs (called before the lattice exists).
  virtual void requireFields(LatticeConfig& config) const { (void)config; }
  virtual void beforeCollision(Lattice& lattice) = 0;
  virtual void afterStep(Lattice& lattice) = 0;
  // Diagnostics by name (e.g. "body0.cd", "body0.nusselt"), added to diagnostics.csv/summary.json.
  virtual void diagnostics(const Lattice& lattice, std::map<std::string, double>& out) const {
    (void)lattice;
    (void)out;
  }
  // Adds to lattice moments what this module's own fields contributed in the last step: the
  // half-force F/(2 rho) and half-source G/2 of u = (sum c f + F/2)/rho, T = sum g + G/2 (Guo,
  // Zheng & Shi 2002, PRE 65:046308, Eq. 20; physics.md Sec. 2.9 step 3), which computeMoments
  // misses once afterStep has cleared those fields. Snapshots call it; lattice units.
  virtual void completeMoments(MacroFields& m) const { (void)m; }
  // Particles/bodies for the snapshot (drawn and exported by the render side).
  virtual void fillSnapshot(Snapshot& snapshot) const { (void)snapshot; }
  // Extra files at the end of a run (e.g. local Nusselt vs angle), written into `out_dir`.
  virtual void writeFinalOutputs(const Lattice& lattice, const std::string& out_dir) const {
    (void)lattice;
    (void)out_dir;
  }
};

}  // namespace thermosed
