// How a validation check passes (src/validation/check.hpp): each kind against its own rule.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "validation/check.hpp"

namespace thermosed {
namespace {

CheckResult make(CheckResult::Kind kind, double value, double reference, double tolerance) {
  CheckResult c;
  c.kind = kind;
  c.value = value;
  c.reference = reference;
  c.tolerance = tolerance;
  return c;
}

TEST(CheckResult, EachKindPassesByItsOwnRule) {
  using K = CheckResult::Kind;
  EXPECT_TRUE(make(K::RelativeError, 1.02, 1.0, 0.03).passed());
  EXPECT_FALSE(make(K::RelativeError, 1.04, 1.0, 0.03).passed());
  EXPECT_TRUE(make(K::Below, 1e-7, 0.0, 1e-6).passed());
  EXPECT_FALSE(make(K::Below, 2e-6, 0.0, 1e-6).passed());
  EXPECT_TRUE(make(K::Within, 2.34, 2.225, 0.125).passed());
  EXPECT_FALSE(make(K::Within, 2.489, 2.225, 0.125).passed());
}

TEST(CheckResult, AReportFailsOnlyWhenItsFigureIsNotFinite) {
  // A reported figure has no reference; a NaN or infinity means the run behind it failed.
  using K = CheckResult::Kind;
  EXPECT_TRUE(make(K::Report, 0.5926, 0.0, 0.0).passed());
  EXPECT_FALSE(make(K::Report, std::nan(""), 0.0, 0.0).passed());
  EXPECT_FALSE(make(K::Report, std::numeric_limits<double>::infinity(), 0.0, 0.0).passed());
}

}  // namespace
}  // namespace thermosed
