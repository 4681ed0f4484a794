#include "ibm/ibm_scene.hpp"

#include "ibm/immersed_body_setup.hpp"

namespace thermosed::ibm {

IbmScene makeIbmScene(const LatticeConfig& config, std::vector<BodySpec> bodies, Lattice::InitialState init) {
  BodyState state;
  auto module = std::make_unique<ImmersedBodies>(addImmersedBodies(std::move(bodies), config, state), config);
  ImmersedBodies* raw = module.get();
  std::vector<std::unique_ptr<SimulationModule>> modules;
  modules.push_back(std::move(module));
  SimulationSetup setup;
  setup.name = "immersed-bodies";
  setup.lattice = config;
  setup.initial = std::move(init);
  IbmScene scene;
  scene.sim = std::make_unique<Simulation>(std::move(setup), std::move(modules), std::move(state));
  scene.bodies = raw;
  return scene;
}

}  // namespace thermosed::ibm
