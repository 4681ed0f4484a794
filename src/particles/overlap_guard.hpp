#pragma once
// The run-stopping check on DEM overlaps: a contact that overlaps by more than a bound
// means the sub-steps do not resolve it or the spring is too soft for the impact, and
// the results are no longer a collision (the caller stops the run, exit status 3).
#include <optional>
#include <string>

#include "particles/dem_integrator.hpp"

namespace thermosed::particles {

// The exit status of a run stopped by an excessive overlap (as for a diverged run).
inline constexpr int kOverlapExitStatus = 3;

// nullopt while report.max_overlap_fraction <= max_overlap_fraction; otherwise a message
// naming both bodies, the overlap, the sub-step and the likely causes.
std::optional<std::string> overlapViolation(const DemStepReport& report, double max_overlap_fraction);

}  // namespace thermosed::particles
