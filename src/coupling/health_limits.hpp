#pragma once
// The limits of a case's stability guard, read from the case as `thermosed run`, the stress
// probe and `bench accuracy` all need them: run.max_mach, run.mach_grace_steps, the range of
// temperatures the case can reach (maximum principle) and tau_g for the guard's messages.
#include "input/case_file.hpp"
#include "input/units.hpp"
#include "sim/health_guard.hpp"

namespace thermosed {

HealthLimits healthLimitsOf(const CaseSpec& spec, const LatticeSetup& setup);

}  // namespace thermosed
