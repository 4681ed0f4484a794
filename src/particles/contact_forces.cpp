#include "particles/contact_forces.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_set>

namespace thermosed::particles {

namespace {

Eigen::Vector2d tangentOf(const Eigen::Vector2d& n) { return {-n.y(), n.x()}; }

void noteOverlap(ContactSweep& sweep, double overlap, double smaller_radius, int i, int j, Wall w) {
  if (overlap <= 0.0) return;
  const double fraction = overlap / smaller_radius;
  if (fraction > sweep.max_overlap_fraction) {
    sweep.max_overlap_fraction = fraction;
    sweep.worst_i = i;
    sweep.worst_j = j;
    sweep.worst_wall = w;
  }
}

// Sub-step fraction in contact before an evaluation for a contact whose reach grew from
// <= 0 at `approach` (normal velocity, positive approaching) over a sub-step h; 1 when it
// acted throughout.
double fractionBefore(double reach, double approach, double h) {
  return approach * h > reach ? reach / (approach * h) : 1.0;
}

std::uint64_t contactKey(int i, int j, Wall w) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(i)) << 32) |
         static_cast<std::uint32_t>(j >= 0 ? j : -1 - static_cast<int>(w));
}

}  // namespace

ContactSweep computeContactForces(const ContactLaw& law, const DiscView& discs, const ContactSearch& candidates,
                                  TangentialHistory& history, const SweepSteps& steps, ContactLoads& loads) {
  const std::size_t n_discs = discs.size();
  loads.force.assign(n_discs, Eigen::Vector2d::Zero());
  loads.closing_force.assign(n_discs, Eigen::Vector2d::Zero());
  loads.torque.assign(n_discs, 0.0);
  loads.closing_torque.assign(n_discs, 0.0);
  std::vector<ActiveContact> previous;
  previous.swap(loads.active);
  if (!(steps.previous > 0.0)) previous.clear();
  ContactSweep sweep;
  const bool has_tangential = law.model != ContactModel::Repulsion;
  double no_spring = 0.0;
  const auto half_velocity =
      steps.velocity.empty() ? std::span<const Eigen::Vector2d>(discs.velocity) : steps.velocity;
  const auto half_spin =
      steps.angular_velocity.empty() ? std::span<const double>(discs.angular_velocity) : steps.angular_velocity;
  auto apply = [&](const ActiveContact& c, double before) {
    const Eigen::Vector2d closing = before < 1.0 ? Eigen::Vector2d(before * (c.force_on_i + c.jump_on_i)) : c.force_on_i;
    loads.force[c.i] += c.force_on_i;
    loads.closing_force[c.i] += closing;
    loads.torque[c.i] += c.torque_i;
    loads.closing_torque[c.i] += before * c.torque_i;
    if (c.j >= 0) {
      loads.force[c.j] -= c.force_on_i;
      loads.closing_force[c.j] -= closing;
      loads.torque[c.j] += c.torque_j;
      loads.closing_torque[c.j] += before * c.torque_j;
    }
    loads.active.push_back(c);
  };
  history.beginSweep();

  const double pair_gap = interactionGap(law, false), wall_gap = interactionGap(law, true);
  for (const PairCandidate& p : candidates.pairs()) {
    const int i = p.i, j = p.j;
    ContactKinematics k;
    k.distance = p.separation.norm();
    k.radius_i = discs.radius[i];
    k.radius_j = discs.radius[j];
    k.overlap = k.radius_i + k.radius_j - k.distance;
    if (has_tangential && k.overlap <= 0.0) continue;
    if (!(k.distance > 0.0)) continue;  // coincident centres: no direction to push along
    const Eigen::Vector2d n = p.separation / k.distance;
    const Eigen::Vector2d t = tangentOf(n);
    const Eigen::Vector2d v_rel = discs.velocity[i] - discs.velocity[j];
    const Eigen::Vector2d half_rel = half_velocity[i] - half_velocity[j];
    k.normal_velocity = v_rel.dot(n);
    k.tangential_velocity =
        v_rel.dot(t) + discs.angular_velocity[i] * k.radius_i + discs.angular_velocity[j] * k.radius_j;
    k.tangential_increment =
        steps.previous * (half_rel.dot(t) + half_spin[i] * k.radius_i + half_spin[j] * k.radius_j);
    k.effective_mass = discs.mass[i] * discs.mass[j] / (discs.mass[i] + discs.mass[j]);
    k.effective_radius = k.radius_i * k.radius_j / (k.radius_i + k.radius_j);

    // The stored spring is oriented from the lower id to the higher one.
    const bool i_lower = discs.id[i] < discs.id[j];
    double* stored = &no_spring;
    if (has_tangential)
      stored = i_lower ? &history.pairSpring(discs.id[i], discs.id[j]) : &history.pairSpring(discs.id[j], discs.id[i]);
    double spring = i_lower ? *stored : -*stored;
    const ContactForce f = contactForce(law, k, spring);
    if (has_tangential) *stored = i_lower ? spring : -spring;

    if (k.overlap > 0.0 || f.normal != 0.0) ++sweep.contacts;
    noteOverlap(sweep, k.overlap, std::min(k.radius_i, k.radius_j), i, j, Wall::Left);
    const ActiveContact c{i, j, Wall::Left, n, k.overlap + pair_gap, -f.normal * n + f.tangential * t,
                          -f.normal_jump * n, k.radius_i * f.tangential, k.radius_j * f.tangential};
    apply(c, fractionBefore(c.reach, half_rel.dot(n), steps.previous));
  }

  for (const WallCandidate& c : candidates.walls()) {
    const int i = c.i;
    ContactKinematics k;
    k.wall = true;
    k.distance = c.distance;
    k.radius_i = discs.radius[i];
    k.overlap = k.radius_i - k.distance;
    if (has_tangential && k.overlap <= 0.0) continue;
    const Eigen::Vector2d n = wallNormal(c.wall);
    const Eigen::Vector2d t = tangentOf(n);
    k.normal_velocity = discs.velocity[i].dot(n);
    k.tangential_velocity = discs.velocity[i].dot(t) + discs.angular_velocity[i] * k.radius_i;
    k.tangential_increment = steps.previous * (half_velocity[i].dot(t) + half_spin[i] * k.radius_i);
    k.effective_mass = discs.mass[i];
    k.effective_radius = k.radius_i;
    double& spring = has_tangential ? history.wallSpring(discs.id[i], c.wall) : no_spring;
    const ContactForce f = contactForce(law, k, spring);

    if (k.overlap > 0.0 || f.normal != 0.0) ++sweep.contacts;
    noteOverlap(sweep, k.overlap, k.radius_i, i, -1, c.wall);
    const ActiveContact a{i, -1, c.wall, n, k.overlap + wall_gap, -f.normal * n + f.tangential * t,
                          -f.normal_jump * n, k.radius_i * f.tangential, 0.0};
    apply(a, fractionBefore(a.reach, half_velocity[i].dot(n), steps.previous));
  }
  history.endSweep();

  // Contacts of the previous evaluation that ended during the sub-step: their reach fell to
  // zero after the fraction f' = reach / (separation speed * h) of it.
  if (!previous.empty()) {
    std::unordered_set<std::uint64_t> still;
    still.reserve(2 * loads.active.size());
    for (const ActiveContact& c : loads.active) still.insert(contactKey(c.i, c.j, c.wall));
    for (const ActiveContact& c : previous) {
      if (still.count(contactKey(c.i, c.j, c.wall))) continue;
      const Eigen::Vector2d rel = c.j >= 0 ? Eigen::Vector2d(half_velocity[c.i] - half_velocity[c.j]) : half_velocity[c.i];
      const double separation = -rel.dot(c.normal) * steps.previous;
      if (!(separation > c.reach)) continue;  // not a straight-line exit: leave the plain trapezoid
      const double after = c.reach / separation;
      const Eigen::Vector2d correction = after * (c.force_on_i + c.jump_on_i) - c.force_on_i;
      loads.closing_force[c.i] += correction;
      loads.closing_torque[c.i] += (after - 1.0) * c.torque_i;
      if (c.j >= 0) {
        loads.closing_force[c.j] -= correction;
        loads.closing_torque[c.j] += (after - 1.0) * c.torque_j;
      }
    }
  }
  return sweep;
}

}  // namespace thermosed::particles
