// The overlap guard: a collision far too stiff for its sub-steps (or a spring far too soft
// for its impact) is reported with both ids; a resolved one is not. And the bookkeeping
// the integrator reports (contacts, deepest pair), and the tangential springs' lifetime.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "particles/contact_timing.hpp"
#include "particles/dem_integrator.hpp"
#include "particles/overlap_guard.hpp"

using namespace thermosed::particles;

namespace {

ContactLaw spring(double k) {
  ContactLaw law;
  law.model = ContactModel::SpringDashpot;
  law.spring_dashpot.normal_stiffness = k;
  law.spring_dashpot.restitution = 0.9;
  return law;
}

// Discs 41 and 7 (ids, not indices) of radius 5 meet head-on at relative speed v, closing
// the initial gap after a fraction `lead` of the first fluid step; returns the report of
// the step with the deepest overlap.
DemStepReport headOn(const ContactLaw& law, double v, int substeps, double lead = 0.5) {
  DiscArrays discs;
  discs.addUniformDisc(41, 5.0, 1.0, {0.0, 0.0}, {0.5 * v, 0.0});
  discs.addUniformDisc(7, 5.0, 1.0, {10.0 + lead * v, 0.0}, {-0.5 * v, 0.0});
  DemDomain domain;
  domain.lo = {-100.0, -100.0};
  domain.hi = {100.0, 100.0};
  DemIntegrator dem(law, domain);
  DemStepReport worst;
  for (int step = 0; step < 200; ++step) {
    const DemStepReport r = dem.advance(discs.view(), FrozenLoads{}, 1.0, substeps);
    if (r.max_overlap_fraction > worst.max_overlap_fraction) worst = r;
  }
  return worst;
}

TEST(DemOverlapGuard, TooFewSubstepsIsReportedWithBothIds) {
  // k = 200 with m* = 39: t_c = pi sqrt(m*/k) = 1.4 fluid steps, taken in one sub-step per
  // step. At v = 1 the discs move 0.9 into each other before the spring acts (18% of R),
  // while the resolved peak overlap is v sqrt(m*/k) = 0.44 (8.9%): the same impact with the
  // rule's sub-steps passes.
  const ContactLaw law = spring(200.0);
  const DemStepReport r = headOn(law, 1.0, 1, 0.1);
  const auto message = overlapViolation(r, 0.1);
  ASSERT_TRUE(message.has_value()) << r.max_overlap_fraction;
  EXPECT_NE(message->find("41"), std::string::npos) << *message;
  EXPECT_NE(message->find(" 7 "), std::string::npos) << *message;
  EXPECT_NE(message->find("too few sub-steps or too soft a spring"), std::string::npos) << *message;
  EXPECT_EQ(kOverlapExitStatus, 3);
  const int resolved = demSubsteps(1.0, linearContactDuration(200.0, 0.5 * std::numbers::pi * 25.0, 0.9), 20);
  EXPECT_FALSE(overlapViolation(headOn(law, 1.0, resolved, 0.1), 0.1).has_value());
}

TEST(DemOverlapGuard, TooSoftSpringIsReported) {
  // Resolved in time but soft: peak overlap v sqrt(m*/k) = 0.2 sqrt(39.3/0.5) = 1.77, i.e. 35% of R.
  const ContactLaw law = spring(0.5);
  const double m_eff = 0.5 * std::numbers::pi * 25.0;
  const DemStepReport r = headOn(law, 0.2, demSubsteps(1.0, linearContactDuration(0.5, m_eff, 0.9), 20));
  ASSERT_TRUE(overlapViolation(r, 0.1).has_value());
  EXPECT_NEAR(r.max_overlap_fraction, 0.2 * std::sqrt(m_eff / 0.5) / 5.0, 0.1 * 0.35);  // damped: a little less
  EXPECT_EQ(r.worstContact(), "discs 41 and 7");
}

TEST(DemOverlapGuard, ResolvedCollisionPasses) {
  // k = 200 resolved by the timing rule: peak overlap 0.02 sqrt(39.3/200) = 0.0089 = 0.18% of R.
  const ContactLaw law = spring(200.0);
  const double m_eff = 0.5 * std::numbers::pi * 25.0;
  const DemStepReport r = headOn(law, 0.02, demSubsteps(1.0, linearContactDuration(200.0, m_eff, 0.9), 20));
  EXPECT_FALSE(overlapViolation(r, 0.1).has_value());
  EXPECT_GT(r.max_overlap_fraction, 0.0);
  EXPECT_LT(r.max_overlap_fraction, 0.0018 * 1.01);
}

TEST(DemIntegrator, ReportsContactsAndKeepsSpringsOnlyWhileTouching) {
  // A disc resting on the floor next to one falling onto it at an angle: two contacts at the
  // end, their springs kept; once the upper disc is lifted off, its spring is dropped.
  DiscArrays discs;
  discs.addUniformDisc(10, 5.0, 1.0, {0.0, 5.0 - 1e-3});
  discs.addUniformDisc(20, 5.0, 1.0, {6.0, 5.0 - 1e-3 + 8.0 - 0.01}, {-0.001, 0.0});
  DemDomain domain;
  domain.lo = {-50.0, 0.0};
  domain.hi = {50.0, 100.0};
  domain.walls[static_cast<int>(Wall::Bottom)] = true;
  DemIntegrator dem(spring(8.0), domain);
  FrozenLoads loads;
  loads.gravity = {0.0, -1e-4};
  const DemStepReport r = dem.advance(discs.view(), loads, 1.0, 10);
  EXPECT_EQ(r.contacts, 2);  // 10-floor and 10-20 (20 is 8.0 above the floor: no floor contact)
  EXPECT_NE(dem.history().findPair(10, 20), nullptr);
  EXPECT_NE(dem.history().findWall(10, Wall::Bottom), nullptr);
  EXPECT_EQ(dem.history().findWall(20, Wall::Bottom), nullptr);
  discs.position[1].y() += 1.0;
  dem.advance(discs.view(), loads, 1.0, 10);
  EXPECT_EQ(dem.history().findPair(10, 20), nullptr);
  EXPECT_EQ(dem.history().size(), 1u);
}

}  // namespace
