#pragma once
// The time loop of `thermosed run` (implemented in src/app/run_loop.cpp): drives a
// Simulation, the file writers, the progress line and, when asked, the renderer.
#include "app/commands.hpp"
#include "io/case_spec.hpp"
#include "io/units.hpp"

namespace thermosed {

// Returns the process exit status: 0 done, 3 diverged (last good output kept), 130 interrupted.
int runSimulation(const CaseSpec& spec, const LatticeSetup& setup, const RunOptions& options);

}  // namespace thermosed
