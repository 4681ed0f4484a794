#include "coupling/simulation_from_case.hpp"

#include "coupling/features.hpp"

namespace thermosed {

SimulationSetup simulationSetup(const CaseSpec& spec, const LatticeSetup& setup) {
  SimulationSetup s;
  s.name = spec.name;
  s.lattice = setup.lattice;
  s.initial = [spec, setup](int x, int y) { return initialState(spec, setup, x, y); };
  s.dx = setup.dx;
  s.dt = setup.dt;
  s.length_scale = setup.length_scale;
  s.temperature_difference = spec.heat.temperature_difference;
  return s;
}

std::unique_ptr<Simulation> buildSimulation(const CaseSpec& spec, const LatticeSetup& setup) {
  SimulationParts parts;
  for (const Feature& f : features()) f.build(spec, setup, parts);
  return std::make_unique<Simulation>(simulationSetup(spec, setup), std::move(parts.modules),
                                      std::move(parts.bodies));
}

}  // namespace thermosed
