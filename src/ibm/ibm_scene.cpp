#include "ibm/ibm_scene.hpp"

namespace thermosed::ibm {

IbmScene makeIbmScene(const LatticeConfig& config, std::vector<BodySpec> bodies, Lattice::InitialState init) {
  auto module = std::make_unique<ImmersedBodies>(std::move(bodies), config);
  ImmersedBodies* raw = module.get();
  std::vector<std::unique_ptr<SimulationModule>> modules;
  modules.push_back(std::move(module));
  SimulationSetup setup;
  setup.name = "immersed-bodies";
  setup.lattice = config;
  setup.initial = std::move(init);
  IbmScene scene;
  scene.sim = std::make_unique<Simulation>(std::move(setup), std::move(modules));
  scene.bodies = raw;
  return scene;
}

}  // namespace thermosed::ibm
