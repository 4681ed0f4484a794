#pragma once
// A Simulation of a lattice with immersed bodies, built in one call: what validation
// set-ups, benchmarks and tests use instead of stepping the module by hand.
//   IbmScene scene = makeIbmScene(config, {cylinder});
//   scene.sim->step();  scene.bodies->bodyDiagnostics(0).cd ...
// The bodies get ids 0, 1, ... in the order given; their state is scene.sim->bodies().
#include <memory>
#include <vector>

#include "ibm/body_spec.hpp"
#include "ibm/immersed_bodies.hpp"
#include "sim/simulation.hpp"

namespace thermosed::ibm {

struct IbmScene {
  std::unique_ptr<Simulation> sim;
  ImmersedBodies* bodies = nullptr;  // owned by sim
  Lattice& lattice() { return sim->lattice(); }
  BodyState& state() { return sim->bodies(); }
  void step(long n) {
    for (long i = 0; i < n; ++i) sim->step();
  }
};

// `init` empty: rest at rho = 1, T = 0.
IbmScene makeIbmScene(const LatticeConfig& config, std::vector<BodySpec> bodies, Lattice::InitialState init = {});

}  // namespace thermosed::ibm
