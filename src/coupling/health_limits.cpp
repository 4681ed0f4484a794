#include "coupling/health_limits.hpp"

#include "coupling/temperature_range.hpp"
#include "input/run_start_spec.hpp"

namespace thermosed {

HealthLimits healthLimitsOf(const CaseSpec& spec, const LatticeSetup& setup) {
  return HealthLimits{spec.run.max_mach, runStart(spec).mach_grace_steps, possibleTemperatureRange(spec),
                      setup.lattice.tau_g};
}

}  // namespace thermosed
