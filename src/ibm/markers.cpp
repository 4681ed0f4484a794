#include "ibm/markers.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace thermosed::ibm {

CircleMarkers circleMarkers(const Eigen::Vector2d& center, double radius, double spacing, bool fluid_inside) {
  if (radius <= 0.0 || spacing <= 0.0) throw std::invalid_argument("circle markers need a positive radius and spacing");
  const double perimeter = 2.0 * std::numbers::pi * radius;
  const int n = std::max(3, static_cast<int>(std::ceil(perimeter / spacing - 1e-9)));
  CircleMarkers m;
  m.arc = perimeter / n;
  m.volume = m.arc * 1.0;  // Delta V_l = ds dx with dx = 1
  m.position.reserve(n);
  m.normal.reserve(n);
  m.angle.reserve(n);
  for (int l = 0; l < n; ++l) {
    const double phi = 2.0 * std::numbers::pi * l / n;
    const Eigen::Vector2d radial(std::cos(phi), std::sin(phi));
    m.position.push_back(center + radius * radial);
    m.normal.push_back(fluid_inside ? Eigen::Vector2d(-radial) : radial);
    m.angle.push_back(phi);
  }
  return m;
}

}  // namespace thermosed::ibm
