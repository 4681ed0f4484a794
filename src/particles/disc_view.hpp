#pragma once
// The particle state the DEM library works on: a non-owning structure-of-arrays view of
// rigid discs, so that the library does not depend on how the simulation stores its
// particles. Lattice units (dx = dt = 1); in 2D a "mass" is per unit depth (rho pi R^2)
// and so are forces, but nothing here assumes a particular unit system.
#include <Eigen/Core>
#include <cstddef>
#include <span>
#include <vector>

namespace thermosed::particles {

struct DiscView {
  std::span<const long> id;               // stable ids: keys of the tangential spring history
  std::span<const double> radius;
  std::span<const double> mass;
  std::span<const double> inertia;        // moment of inertia about the centre (m R^2 / 2 for a uniform disc)
  std::span<Eigen::Vector2d> position;
  std::span<Eigen::Vector2d> velocity;
  std::span<double> angular_velocity;     // counter-clockwise positive
  std::span<double> angle;                // orientation; may be empty (not tracked)

  std::size_t size() const { return radius.size(); }
};

// Throws std::invalid_argument when the arrays differ in length or a radius, mass or
// inertia is not positive.
void validateDiscView(const DiscView& discs);

// Owning storage behind a DiscView, for tests, benchmarks and small drivers.
struct DiscArrays {
  std::vector<long> id;
  std::vector<double> radius, mass, inertia;
  std::vector<Eigen::Vector2d> position, velocity;
  std::vector<double> angular_velocity, angle;

  // A uniform disc of density `density` (mass per unit area): m = rho pi R^2, I = m R^2 / 2.
  void addUniformDisc(long disc_id, double disc_radius, double density, const Eigen::Vector2d& centre,
                      const Eigen::Vector2d& disc_velocity = Eigen::Vector2d::Zero(), double spin = 0.0);
  std::size_t size() const { return radius.size(); }
  DiscView view();
};

}  // namespace thermosed::particles
