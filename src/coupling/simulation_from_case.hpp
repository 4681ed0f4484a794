#pragma once
// A case file's Simulation: its lattice set-up and initial state from [initial], plus
// what every feature builds for it (coupling/features.hpp).
#include <memory>

#include "input/case_spec.hpp"
#include "input/units.hpp"
#include "sim/simulation.hpp"

namespace thermosed {

SimulationSetup simulationSetup(const CaseSpec& spec, const LatticeSetup& setup);
std::unique_ptr<Simulation> buildSimulation(const CaseSpec& spec, const LatticeSetup& setup);

}  // namespace thermosed
