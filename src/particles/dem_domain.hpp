#pragma once
// The rectangular box the discs live in: each side is a straight wall or not, and a pair
// of opposite sides without walls may be periodic. Wall lines lie on the box edges (for
// half-way bounce-back the caller puts them half a node outside the first and last nodes).
#include <Eigen/Core>
#include <array>

namespace thermosed::particles {

enum class Wall { Left = 0, Right = 1, Bottom = 2, Top = 3 };
const char* wallName(Wall w);

struct DemDomain {
  Eigen::Vector2d lo{0.0, 0.0}, hi{1.0, 1.0};
  bool periodic_x = false, periodic_y = false;
  std::array<bool, 4> walls{false, false, false, false};  // indexed by Wall

  bool hasWall(Wall w) const { return walls[static_cast<int>(w)]; }
  Eigen::Vector2d length() const { return hi - lo; }
  // Minimum-image separation b - a in the periodic directions.
  Eigen::Vector2d separation(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;
  // Maps a position back into [lo, hi) in the periodic directions.
  Eigen::Vector2d wrap(Eigen::Vector2d p) const;
};

// A closed box with four walls.
DemDomain closedBox(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi);

// Throws std::invalid_argument for an empty box or a periodic direction with a wall.
void validateDomain(const DemDomain& domain);

// Distance from `centre` to the wall line, and the unit normal pointing from the centre
// towards the wall.
double distanceToWall(const DemDomain& domain, Wall w, const Eigen::Vector2d& centre);
Eigen::Vector2d wallNormal(Wall w);

}  // namespace thermosed::particles
