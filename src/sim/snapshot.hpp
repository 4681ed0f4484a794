#pragma once
// An immutable picture of the simulation at one output time. The simulation thread
// publishes it; the render pipeline, the GUI and the file writers only read it.
// Positions and lengths are in lattice units (node spacing 1, node (i, j) at (i, j));
// `dx` and `dt` convert to physical units (metres, seconds).
#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

namespace thermosed {

struct ParticleSnapshot {
  int id = 0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
  double angular_velocity = 0.0;
  double radius = 1.0;
  double temperature = 0.0;  // surface temperature (Dirichlet value, or Neumann mean)
  double heat_rate = 0.0;    // heat leaving the particle per unit depth [lattice]
  bool fixed = false;        // a held body (cylinder) rather than a free particle
};

struct Snapshot {
  std::string case_name;
  long step = 0;
  double time = 0.0;  // physical seconds (= step * dt)
  double dx = 1.0;    // metres per lattice spacing
  double dt = 1.0;    // seconds per time step
  double density_scale = 1.0;  // kg/m^3 per unit of lattice density (rho_0); 1 keeps exports dimensionless
  std::string temperature_unit;  // shown on colour bars, e.g. "K"; empty: the case's own units
  int nx = 0, ny = 0;
  bool thermal = false;

  // Fields on the nodes, row-major (index = y * nx + x); a field nobody asked for is empty.
  std::vector<double> density, ux, uy, temperature, vorticity;

  std::vector<ParticleSnapshot> particles;
  // Past centre positions per particle, oldest first, same order as `particles`.
  std::vector<std::vector<Eigen::Vector2d>> trajectories;

  std::map<std::string, double> diagnostics;  // filled only when requested
};

// Which parts of a snapshot the consumers need; the simulation computes nothing else.
struct SnapshotRequest {
  bool density = false, velocity = false, temperature = false, vorticity = false;
  bool particles = true;
  bool diagnostics = false;   // the diagnostics map (a second pass over the fields)
  int trajectory_length = 0;  // points kept per particle, 0 = none
  bool any_field() const { return density || velocity || temperature || vorticity; }
  // Several consumers (render, VTK export) share one snapshot: ask for the union.
  void merge(const SnapshotRequest& other) {
    density = density || other.density;
    velocity = velocity || other.velocity;
    temperature = temperature || other.temperature;
    vorticity = vorticity || other.vorticity;
    particles = particles || other.particles;
    diagnostics = diagnostics || other.diagnostics;
    trajectory_length = trajectory_length > other.trajectory_length ? trajectory_length : other.trajectory_length;
  }
};

}  // namespace thermosed
