#pragma once
// Shared by the DEM tests: one head-on collision without fluid, two discs or a disc and
// the bottom wall, stepped one DEM sub-step at a time so that the moments of touching and
// separating can be interpolated between sub-steps.
#include <algorithm>
#include <cmath>

#include "particles/contact_timing.hpp"
#include "particles/dem_integrator.hpp"

namespace thermosed::particles::testing {

struct CollisionResult {
  double restitution = 0.0;      // -(relative normal velocity after) / (before)
  double contact_time = 0.0;     // from touching to separating, interpolated between sub-steps
  double kinetic_before = 0.0, kinetic_after = 0.0;
  double max_overlap = 0.0;      // largest overlap, length
  int substeps_per_unit = 0;     // sub-steps per unit time used
};

// Discs of density 1 with radii r_a and r_b approach at relative speed `speed` along x
// (r_b <= 0: disc a falls onto the bottom wall instead). `substeps_per_unit` sub-steps
// per unit time (fluid step). `phase` in [0, 1) places the moment of touching within a
// sub-step (the integration error depends on it).
inline CollisionResult collide(const ContactLaw& law, double r_a, double r_b, double speed, int substeps_per_unit,
                               double phase = 0.37) {
  const bool wall = r_b <= 0.0;
  DiscArrays discs;
  DemDomain domain;
  domain.lo = {-200.0, -200.0};
  domain.hi = {200.0, 200.0};
  // Touching after 2 + phase sub-steps.
  const double start_gap = (2.0 + phase) * speed / substeps_per_unit + interactionGap(law, wall);
  if (wall) {
    domain.lo.y() = 0.0;
    domain.walls[static_cast<int>(Wall::Bottom)] = true;
    discs.addUniformDisc(1, r_a, 1.0, {0.0, r_a + start_gap}, {0.0, -speed});
  } else {
    discs.addUniformDisc(1, r_a, 1.0, {0.0, 0.0}, {0.5 * speed, 0.0});
    discs.addUniformDisc(2, r_b, 1.0, {r_a + r_b + start_gap, 0.0}, {-0.5 * speed, 0.0});
  }
  auto gap = [&] {
    return wall ? discs.position[0].y() - r_a : discs.position[1].x() - discs.position[0].x() - r_a - r_b;
  };
  auto relativeNormalVelocity = [&] {  // positive while separating
    return wall ? discs.velocity[0].y() : discs.velocity[1].x() - discs.velocity[0].x();
  };
  auto kinetic = [&] {
    double e = 0.0;
    for (std::size_t i = 0; i < discs.size(); ++i)
      e += 0.5 * discs.mass[i] * discs.velocity[i].squaredNorm() +
           0.5 * discs.inertia[i] * discs.angular_velocity[i] * discs.angular_velocity[i];
    return e;
  };

  CollisionResult r;
  r.substeps_per_unit = substeps_per_unit;
  r.kinetic_before = kinetic();
  const double v_before = relativeNormalVelocity();
  DemIntegrator dem(law, domain);
  const double h = 1.0 / substeps_per_unit;
  double t = 0.0, touched = -1.0, separated = -1.0;
  const double range = interactionGap(law, wall);
  for (long s = 0; s < 100000L * substeps_per_unit && separated < 0.0; ++s) {
    const double g0 = gap();
    dem.advance(discs.view(), FrozenLoads{}, h, 1);
    t += h;
    const double g1 = gap();
    r.max_overlap = std::max(r.max_overlap, -g1);
    // Entering and leaving the law's reach (gap = 0 for the contact laws).
    if (touched < 0.0 && g0 > range && g1 <= range) touched = t - h * (range - g1) / (g0 - g1);
    if (touched >= 0.0 && g0 <= range && g1 > range) separated = t - h * (g1 - range) / (g1 - g0);
  }
  r.contact_time = separated - touched;
  r.restitution = -relativeNormalVelocity() / v_before;
  r.kinetic_after = kinetic();
  return r;
}

}  // namespace thermosed::particles::testing
