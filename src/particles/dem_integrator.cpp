#include "particles/dem_integrator.hpp"

#include <algorithm>
#include <stdexcept>

namespace thermosed::particles {

std::string DemStepReport::worstContact() const {
  if (id_a < 0 && !wall) return "";
  if (wall) return "disc " + std::to_string(id_a) + " and the " + wallName(*wall);
  return "discs " + std::to_string(id_a) + " and " + std::to_string(id_b);
}

DemIntegrator::DemIntegrator(const ContactLaw& law, const DemDomain& domain) : law_(law), domain_(domain) {
  validateContactLaw(law_);
  validateDomain(domain_);
}

ContactSweep DemIntegrator::sweep(const DiscView& discs, const SweepSteps& steps) {
  search_.search(domain_, discs.position, discs.radius, interactionGap(law_, false), interactionGap(law_, true));
  return computeContactForces(law_, discs, search_, history_, steps, loads_);
}

DemStepReport DemIntegrator::advance(const DiscView& discs, const FrozenLoads& loads, double dt, int substeps) {
  validateDiscView(discs);
  if (substeps < 1) throw std::invalid_argument("DEM advance: substeps must be >= 1");
  const std::size_t n = discs.size();
  if ((!loads.force.empty() && loads.force.size() != n) || (!loads.torque.empty() && loads.torque.size() != n))
    throw std::invalid_argument("DEM advance: frozen loads and discs differ in length");
  half_velocity_.resize(n);
  half_spin_.resize(n);

  DemStepReport report;
  report.substeps = substeps;
  auto note = [&](const ContactSweep& s, int substep) {
    report.contacts = s.contacts;
    report.max_contacts = std::max(report.max_contacts, s.contacts);
    if (s.max_overlap_fraction > report.max_overlap_fraction) {
      report.max_overlap_fraction = s.max_overlap_fraction;
      report.id_a = discs.id[s.worst_i];
      report.id_b = s.worst_j >= 0 ? discs.id[s.worst_j] : -1;
      report.wall = s.worst_j >= 0 ? std::nullopt : std::optional<Wall>(s.worst_wall);
      report.substep = substep;
    }
  };

  const Eigen::Vector2d weight_acceleration = (1.0 - loads.fluid_density_ratio) * loads.gravity;
  auto acceleration = [&](const std::vector<Eigen::Vector2d>& contact, std::size_t i) {
    Eigen::Vector2d f = contact[i];
    if (!loads.force.empty()) f += loads.force[i];
    return Eigen::Vector2d(f / discs.mass[i] + weight_acceleration);
  };
  auto angularAcceleration = [&](const std::vector<double>& contact, std::size_t i) {
    const double t = contact[i] + (loads.torque.empty() ? 0.0 : loads.torque[i]);
    return t / discs.inertia[i];
  };

  // The forces at the start: the caller may have moved the discs since the last step.
  const double h = dt / substeps;
  note(sweep(discs, SweepSteps{}), 0);
  const bool track_angle = !discs.angle.empty();
  for (int s = 1; s <= substeps; ++s) {
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector2d a = acceleration(loads_.force, i);
      const double alpha = angularAcceleration(loads_.torque, i);
      half_velocity_[i] = discs.velocity[i] + 0.5 * h * a;
      half_spin_[i] = discs.angular_velocity[i] + 0.5 * h * alpha;
      discs.position[i] = domain_.wrap(discs.position[i] + h * half_velocity_[i]);
      if (track_angle) discs.angle[i] += h * half_spin_[i];
      discs.velocity[i] += h * a;  // v*: the predicted velocity the damping sees
      discs.angular_velocity[i] += h * alpha;
    }
    note(sweep(discs, SweepSteps{h, half_velocity_, half_spin_}), s);
    for (std::size_t i = 0; i < n; ++i) {
      discs.velocity[i] = half_velocity_[i] + 0.5 * h * acceleration(loads_.closing_force, i);
      discs.angular_velocity[i] = half_spin_[i] + 0.5 * h * angularAcceleration(loads_.closing_torque, i);
    }
  }
  return report;
}

}  // namespace thermosed::particles
