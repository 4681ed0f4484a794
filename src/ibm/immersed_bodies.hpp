#pragma once
// Immersed circular bodies as a time-loop module: no-slip by explicit direct forcing
// (optionally multi-direct forcing), and a Dirichlet or Neumann thermal condition by a
// spread heat source (physics.md Sec. 2.9 steps 1-3 and 6, Sec. 3.3-3.6). Lattice units.
//
// Integrator's use:
//   ImmersedBodies ibm(bodies, config);   // bodies: std::vector<BodySpec>, config: the LatticeConfig
//   ibm.requireFields(config);            // before Lattice::create(config)
//   every step: ibm.beforeCollision(lat); lat.advance(1); ibm.afterStep(lat);
// A case with no [[body]] should not construct the module at all (then it costs nothing).
//
// Per step: the fields this module spread last step are zeroed at its band nodes in
// afterStep, so beforeCollision gathers the predictor u*, T* (physics.md Sec. 2.9 step 1),
// computes marker forces and heat sources from them and adds their spread to the lattice's
// force and heat-source fields, which the collision then applies. It also sets the lattice's
// field-row window (Lattice::setFieldRows) to the rows of its band, so the rest of the
// domain runs the kernel without the fields: another module spreading into the same fields
// would have to widen that window.
#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "ibm/body_spec.hpp"
#include "ibm/markers.hpp"
#include "ibm/transfer.hpp"
#include "lattice/lattice.hpp"
#include "sim/module.hpp"

namespace thermosed::ibm {

// One body's integral figures after the last step.
struct BodyDiagnostics {
  Eigen::Vector2d force_ib = Eigen::Vector2d::Zero();  // -sum F_l dV_l, IB reaction on the body
  Eigen::Vector2d force = Eigen::Vector2d::Zero();     // hydrodynamic: force_ib + d/dt internal momentum
  double torque_ib = 0.0, torque = 0.0;                // about the centre, counter-clockwise
  double cd = 0.0, cl = 0.0;                           // F / (rho U^2 D / 2), drag along +x, lift along +y
  // Heat given to the fluid per step, sum S_l dV_l [T dx^2/dt], rho c_p = 1; positive when the
  // body heats the fluid (physics.md Sec. 3.4 writes Q_tot = -rho c_p sum S dV with "positive =
  // leaving the particle": with S > 0 heating the fluid the sign there is reversed).
  double heat_rate = 0.0;
  double surface_heat_rate = 0.0;  // heat_rate minus d/dt of the internal heat content (when tracked)
  double nusselt = 0.0;            // surface mean of the local Nusselt number
  double nusselt_mean_temperature = 0.0;  // Neumann: q D / (k (mean T_w - T_inf)); Dirichlet: = nusselt
  // Mean surface temperature: Dirichlet, I[T] at the markers after the correction; Neumann,
  // T_w extrapolated from the fluid-side probes (Sec. 3.5 step 6), since I[T] at the marker
  // averages across the smeared interface and reads low.
  double surface_temperature = 0.0;
  double gradient_prescribed = 0.0;       // Neumann: -q / alpha
  double gradient_achieved = 0.0;         // Neumann: mean fluid-side dT/dn from the probes (Sec. 3.5 step 4)
  double gradient_error_max = 0.0;        // Neumann: max |achieved - prescribed| over the markers
  double hottest_angle_deg = 0.0;         // polar angle of the hottest marker
  double velocity_slip_max = 0.0;         // max |U_l - I[u]| after the forcing
  double temperature_slip_max = 0.0;      // Dirichlet: max |T_w - I[T]| after the correction
  int forcing_iterations_used = 0;
};

// Per-marker values after the last step (the CSV of writeFinalOutputs).
struct SurfacePoint {
  double angle_deg = 0.0;  // polar angle of X_l - X_c, counter-clockwise from +x
  Eigen::Vector2d position, normal;
  Eigen::Vector2d force_density;  // F_l on the fluid
  double heat_flux = 0.0;         // heat into the fluid per unit length, S_l dV_l / ds
  double temperature = 0.0;       // I[T] at the marker after the correction
  double temperature_extrapolated = 0.0;  // Neumann: quadratic extrapolation of the fluid-side probes
  double gradient = 0.0;          // Neumann: achieved fluid-side dT/dn
  double nusselt = 0.0;  // q_l D / (k (T_w - T_inf)); Neumann with the extrapolated T_w
};

class ImmersedBodies final : public SimulationModule {
 public:
  ImmersedBodies(std::vector<BodySpec> bodies, const LatticeConfig& config);

  std::string name() const override { return "immersed_bodies"; }
  void requireFields(LatticeConfig& config) const override;
  void beforeCollision(Lattice& lattice) override;
  void afterStep(Lattice& lattice) override;
  // The last step's spread force and heat source, at the band nodes (one step old).
  void completeMoments(MacroFields& m) const override;
  void diagnostics(const Lattice& lattice, std::map<std::string, double>& out) const override;
  void fillSnapshot(Snapshot& snapshot) const override;
  // Writes "<out_dir>/<body name>_surface.csv" (local values against the angle) per body.
  void writeFinalOutputs(const Lattice& lattice, const std::string& out_dir) const override;

  std::size_t bodyCount() const { return bodies_.size(); }
  const BodySpec& spec(std::size_t b) const { return bodies_[b].spec; }
  const BodyDiagnostics& bodyDiagnostics(std::size_t b) const { return bodies_[b].diag; }
  std::vector<SurfacePoint> surface(std::size_t b) const;
  // Heat spread into the fluid since the start, sum over steps and nodes of G [T dx^2].
  double heatInjected() const { return heat_injected_; }
  // Number of lattice nodes the module touches per step.
  std::size_t bandSize() const { return op_.bandSize(); }

 private:
  struct Body {
    BodySpec spec;
    CircleMarkers markers;
    std::size_t begin = 0, end = 0;  // global marker range
    std::size_t probe_begin = 0;     // Neumann: first probe point (4 per marker: -2h, -h, +h, +2h)
    bool internal = false;           // tracks the momentum and heat of the fluid inside
    std::vector<std::size_t> inner_nodes;
    std::vector<double> inner_fraction;
    std::vector<Eigen::Vector2d> inner_offset;
    bool have_previous = false;
    Eigen::Vector2d momentum = Eigen::Vector2d::Zero();
    double angular_momentum = 0.0, heat = 0.0;
    BodyDiagnostics diag;
  };

  void buildGeometry();
  void buildInterior(Body& body) const;
  void thermalForcing(const Lattice& lattice);
  void velocityForcing(const Lattice& lattice);
  void updateDiagnostics(const Lattice& lattice);

  std::vector<Body> bodies_;
  GridInfo grid_;
  int band_rows_[2] = {0, 0};  // interior rows [first, last + 1) of the band
  bool thermal_lattice_ = false, any_thermal_body_ = false;
  int max_forcing_iterations_ = 1, max_thermal_iterations_ = 1;
  double alpha_ = 0.0;  // thermal diffusivity of the last step [dx^2/dt]

  // Global marker arrays (all bodies), then probe points.
  std::vector<Eigen::Vector2d> points_;
  std::size_t marker_count_ = 0;
  std::vector<double> volume_;          // dV_l
  std::vector<Eigen::Vector2d> target_; // U_l
  std::vector<int> body_of_;
  TransferOperator op_;

  // Band fields.
  std::vector<NodeMoments> moments_;
  std::vector<double> rho_b_, ux_b_, uy_b_, T_b_, fx_b_, fy_b_, G_b_, work_b_;
  // Point fields.
  std::vector<double> p_rho_, p_a_, p_b_, p_T_, spread_x_, spread_y_, spread_s_;
  std::vector<Eigen::Vector2d> force_;  // F_l
  std::vector<double> source_;          // S_l (Dirichlet) or sigma_l (Neumann)
  std::vector<double> surface_T_;       // I[T] after the correction at every point
  bool spread_heat_ = false;            // the heat-source field holds our spread
  double heat_injected_ = 0.0;
  long steps_ = 0;
};

}  // namespace thermosed::ibm
