#pragma once
// One evaluation of every contact force: the candidates of a ContactSearch through a
// ContactLaw, summed per disc, with the tangential springs carried in a TangentialHistory.
#include <Eigen/Core>
#include <span>
#include <vector>

#include "particles/contact_law.hpp"
#include "particles/contact_search.hpp"
#include "particles/disc_view.hpp"
#include "particles/tangential_history.hpp"

namespace thermosed::particles {

struct ContactSweep {
  int contacts = 0;                   // interactions that overlap or exert a force
  double max_overlap_fraction = 0.0;  // largest overlap / smaller radius (0: none overlaps)
  int worst_i = -1, worst_j = -1;     // indices of that contact; worst_j = -1 for a wall
  Wall worst_wall = Wall::Left;
};

// The sub-step that led to an evaluation.
struct SweepSteps {
  double previous = 0.0;  // its length h; 0: none (a fresh start: the springs do not advance)
  // Its half-step velocities: the springs advance by the slip at these velocities (midpoint
  // rule) and the onset and end of a contact are located with them (the centres moved in a
  // straight line at them). Empty: the discs' own velocities.
  std::span<const Eigen::Vector2d> velocity;
  std::span<const double> angular_velocity;
};

// A contact acting at an evaluation, remembered for the next one.
struct ActiveContact {
  int i = 0, j = -1;  // j = -1: a wall
  Wall wall = Wall::Left;
  Eigen::Vector2d normal;            // n
  double reach = 0.0;                // overlap + the law's interaction gap (> 0 while acting)
  Eigen::Vector2d force_on_i, jump_on_i;
  double torque_i = 0.0, torque_j = 0.0;
};

// The contact forces of one evaluation, per disc. Velocity Verlet integrates a force by the
// trapezoidal rule, h/2 (F_n + F_{n+1}), which is only first-order accurate when a contact
// begins or ends within the sub-step and its force jumps (the linear dashpot's eta v_n).
// The closing kick of the sub-step therefore takes the trapezoid over the part in contact:
//   began a fraction f before this evaluation:   f (F_{n+1} + J_{n+1})  instead of F_{n+1};
//   ended a fraction f' after the previous one:  f' (F_n + J_n) - F_n   added (the opening
//   kick already took F_n),
// with J the jump (ContactForce::normal_jump; the tangential force is taken as continuous,
// weight f alone). The fractions follow from the reach and the half-step velocity.
struct ContactLoads {
  std::vector<Eigen::Vector2d> force, closing_force;
  std::vector<double> torque, closing_torque;
  std::vector<ActiveContact> active;  // the contacts of this evaluation
};

// Fills `loads` for every disc (force and torque: the forces at this instant; closing_*:
// for the kick that ends the sub-step); loads.active must hold the previous evaluation's
// contacts when steps.previous > 0. The damping and friction use the discs' velocities.
// Springs of contacts that ended are dropped.
ContactSweep computeContactForces(const ContactLaw& law, const DiscView& discs, const ContactSearch& candidates,
                                  TangentialHistory& history, const SweepSteps& steps, ContactLoads& loads);

}  // namespace thermosed::particles
