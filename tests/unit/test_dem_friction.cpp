// A disc launched without spin along a floor, pressed onto it by gravity: Coulomb friction
// slows the sliding and spins the disc up until it rolls without slip.
//   Linear momentum:  m (v0 - v) = J;   angular momentum about the centre: I |omega| = J R
//   with I = m R^2 / 2 and rolling |omega| R = v:  m R^2/2 * v / R = R m (v0 - v)  =>  v = 2/3 v0.
// (The classic billiard result, e.g. Landau & Lifshitz, Mechanics; independent of mu.)
// Rolling to +x on a floor is clockwise: omega R = -v in the counter-clockwise convention.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "particles/contact_timing.hpp"
#include "particles/dem_integrator.hpp"

using namespace thermosed::particles;

namespace {

struct RollingResult {
  double v_final = 0.0, omega_r_final = 0.0;
  double slip_end_time = -1.0;  // first time |v + omega R| < 1% of v0
};

RollingResult slideToRolling(const ContactLaw& law, double static_overlap, int substeps) {
  const double R = 5.0, v0 = 0.01, g = 1e-4;
  DiscArrays discs;
  discs.addUniformDisc(4, R, 1.0, {0.0, R - static_overlap}, {v0, 0.0});
  DemDomain domain;
  domain.lo = {-100.0, 0.0};
  domain.hi = {100.0, 100.0};
  domain.walls[static_cast<int>(Wall::Bottom)] = true;
  DemIntegrator dem(law, domain);
  FrozenLoads loads;
  loads.gravity = {0.0, -g};
  RollingResult r;
  for (int step = 1; step <= 800; ++step) {
    dem.advance(discs.view(), loads, 1.0, substeps);
    if (r.slip_end_time < 0 && std::abs(discs.velocity[0].x() + discs.angular_velocity[0] * R) < 0.01 * v0)
      r.slip_end_time = step;
  }
  r.v_final = discs.velocity[0].x() / v0;
  r.omega_r_final = discs.angular_velocity[0] * R / v0;
  return r;
}

void expectRollingAtTwoThirds(const RollingResult& r, double mu, double g) {
  // The floor's forces act through the contact point, so m v - I omega / R is conserved by
  // each kick exactly (the contact force enters v and omega with the same lever arm): once
  // it rolls, v = 2/3 v0 to round-off, whatever the sub-step. What can fail is the torque's
  // sign or arm, and the slip not ending; 1e-6 of v0 leaves room for the tangential spring's
  // ring-down (measured: both within 1e-14 after 800 steps).
  EXPECT_NEAR(r.v_final, 2.0 / 3.0, 1e-6);
  EXPECT_NEAR(r.omega_r_final, -r.v_final, 1e-6);
  // Sliding decelerates at mu g while omega R grows at 2 mu g: rolling after v0 / (3 mu g).
  const double t_roll = 0.01 / (3.0 * mu * g);
  EXPECT_NEAR(r.slip_end_time, t_roll, 0.1 * t_roll);
}

TEST(DemFriction, SlidingDiscEndsRollingAtTwoThirdsSpringDashpot) {
  ContactLaw law;
  law.model = ContactModel::SpringDashpot;
  law.spring_dashpot.normal_stiffness = 8.0;
  law.spring_dashpot.restitution = 0.5;
  law.spring_dashpot.friction = 0.3;
  const double m = std::numbers::pi * 25.0;
  const int n = demSubsteps(1.0, linearContactDuration(8.0, m, 0.5), 20);
  expectRollingAtTwoThirds(slideToRolling(law, m * 1e-4 / 8.0, n), 0.3, 1e-4);
}

TEST(DemFriction, SlidingDiscEndsRollingAtTwoThirdsHertz) {
  ContactLaw law;
  law.model = ContactModel::Hertz;
  law.hertz.modulus = 1.0;
  law.hertz.restitution = 0.5;
  law.hertz.friction = 0.3;
  const double m = std::numbers::pi * 25.0;
  // Static overlap of the Hertz law: m g = 4/3 E* sqrt(R) delta^{3/2}.
  const double delta = std::pow(0.75 * m * 1e-4 / std::sqrt(5.0), 2.0 / 3.0);
  const int n = demSubsteps(1.0, hertzContactDuration(1.0, 5.0, m, 0.01), 20);
  expectRollingAtTwoThirds(slideToRolling(law, delta, n), 0.3, 1e-4);
}

}  // namespace
