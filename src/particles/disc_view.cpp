#include "particles/disc_view.hpp"

#include <numbers>
#include <stdexcept>
#include <string>

namespace thermosed::particles {

void validateDiscView(const DiscView& discs) {
  const std::size_t n = discs.size();
  if (discs.id.size() != n || discs.mass.size() != n || discs.inertia.size() != n || discs.position.size() != n ||
      discs.velocity.size() != n || discs.angular_velocity.size() != n || (!discs.angle.empty() && discs.angle.size() != n))
    throw std::invalid_argument("DEM disc arrays differ in length");
  for (std::size_t i = 0; i < n; ++i)
    if (!(discs.radius[i] > 0.0) || !(discs.mass[i] > 0.0) || !(discs.inertia[i] > 0.0))
      throw std::invalid_argument("DEM disc " + std::to_string(discs.id[i]) +
                                  ": radius, mass and inertia must be positive");
}

void DiscArrays::addUniformDisc(long disc_id, double disc_radius, double density, const Eigen::Vector2d& centre,
                                const Eigen::Vector2d& disc_velocity, double spin) {
  const double m = density * std::numbers::pi * disc_radius * disc_radius;
  id.push_back(disc_id);
  radius.push_back(disc_radius);
  mass.push_back(m);
  inertia.push_back(0.5 * m * disc_radius * disc_radius);
  position.push_back(centre);
  velocity.push_back(disc_velocity);
  angular_velocity.push_back(spin);
  angle.push_back(0.0);
}

DiscView DiscArrays::view() {
  return DiscView{id, radius, mass, inertia, position, velocity, angular_velocity, angle};
}

}  // namespace thermosed::particles
