#include "particles/dem_domain.hpp"

#include <cmath>
#include <stdexcept>

namespace thermosed::particles {

const char* wallName(Wall w) {
  switch (w) {
    case Wall::Left: return "left wall";
    case Wall::Right: return "right wall";
    case Wall::Bottom: return "bottom wall";
    case Wall::Top: return "top wall";
  }
  return "wall";
}

Eigen::Vector2d DemDomain::separation(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  Eigen::Vector2d d = b - a;
  const Eigen::Vector2d L = length();
  if (periodic_x) d.x() -= L.x() * std::round(d.x() / L.x());
  if (periodic_y) d.y() -= L.y() * std::round(d.y() / L.y());
  return d;
}

Eigen::Vector2d DemDomain::wrap(Eigen::Vector2d p) const {
  const Eigen::Vector2d L = length();
  for (int k = 0; k < 2; ++k) {
    if (!(k == 0 ? periodic_x : periodic_y)) continue;
    p[k] = lo[k] + (p[k] - lo[k]) - L[k] * std::floor((p[k] - lo[k]) / L[k]);
    if (p[k] >= hi[k]) p[k] = lo[k];  // floor rounding at the upper edge
  }
  return p;
}

DemDomain closedBox(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  DemDomain d;
  d.lo = lo;
  d.hi = hi;
  d.walls = {true, true, true, true};
  return d;
}

void validateDomain(const DemDomain& domain) {
  if (!(domain.hi.x() > domain.lo.x()) || !(domain.hi.y() > domain.lo.y()))
    throw std::invalid_argument("DEM domain: hi must exceed lo in x and y");
  if (domain.periodic_x && (domain.hasWall(Wall::Left) || domain.hasWall(Wall::Right)))
    throw std::invalid_argument("DEM domain: periodic x with a left or right wall");
  if (domain.periodic_y && (domain.hasWall(Wall::Bottom) || domain.hasWall(Wall::Top)))
    throw std::invalid_argument("DEM domain: periodic y with a bottom or top wall");
}

double distanceToWall(const DemDomain& domain, Wall w, const Eigen::Vector2d& centre) {
  switch (w) {
    case Wall::Left: return centre.x() - domain.lo.x();
    case Wall::Right: return domain.hi.x() - centre.x();
    case Wall::Bottom: return centre.y() - domain.lo.y();
    case Wall::Top: return domain.hi.y() - centre.y();
  }
  return 0.0;
}

Eigen::Vector2d wallNormal(Wall w) {
  switch (w) {
    case Wall::Left: return {-1.0, 0.0};
    case Wall::Right: return {1.0, 0.0};
    case Wall::Bottom: return {0.0, -1.0};
    case Wall::Top: return {0.0, 1.0};
  }
  return {0.0, 0.0};
}

}  // namespace thermosed::particles
