// Full-resolution lattice checks (ctest -L validation): every check of the
// `thermosed validate` LBM groups must pass (tolerances and sources live in the checks).
#include <gtest/gtest.h>

#include "validation/check.hpp"

using namespace thermosed;

TEST(Validation, EveryLatticeCheckPasses) {
  ValidationContext ctx{"out/validation", false, {}};
  for (const auto& g : allCheckGroups()) {
    for (const auto& r : g.run(ctx)) {
      EXPECT_TRUE(r.passed()) << r.name << ": value " << r.value << " reference " << r.reference << " tolerance "
                              << r.tolerance << " (" << r.source << ")";
    }
  }
}
