#include "particles/overlap_guard.hpp"

#include <cstdio>

namespace thermosed::particles {

std::optional<std::string> overlapViolation(const DemStepReport& report, double max_overlap_fraction) {
  if (!(report.max_overlap_fraction > max_overlap_fraction)) return std::nullopt;
  char numbers[160];
  std::snprintf(numbers, sizeof numbers, " overlap by %.4g%% of the smaller radius (bound %.4g%%) at DEM sub-step %d of %d",
                100.0 * report.max_overlap_fraction, 100.0 * max_overlap_fraction, report.substep, report.substeps);
  return report.worstContact() + numbers +
         ": too few sub-steps or too soft a spring (raise contact.substeps or contact.steps_per_contact, "
         "or the contact stiffness)";
}

}  // namespace thermosed::particles
