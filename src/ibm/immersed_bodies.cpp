#include "ibm/immersed_bodies.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "util/atomic_file.hpp"

namespace thermosed::ibm {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// Value and first derivative at s = 0 of the quadratic through (s_j, T_j), j = 0..2
// (Lagrange weights): the one-sided surface extrapolation of physics.md Sec. 3.5 steps 2, 4, 6.
struct Extrapolation {
  double value[3], slope[3];
};
Extrapolation quadraticAtZero(const double s[3]) {
  Extrapolation e{};
  for (int j = 0; j < 3; ++j) {
    const int a = (j + 1) % 3, b = (j + 2) % 3;
    const double den = (s[j] - s[a]) * (s[j] - s[b]);
    e.value[j] = (0.0 - s[a]) * (0.0 - s[b]) / den;
    e.slope[j] = ((0.0 - s[a]) + (0.0 - s[b])) / den;
  }
  return e;
}

// Probe k of a Neumann marker sits at X_l + kProbeSide[k] (a + kProbeStep[k] h) n_l.
constexpr int kProbes = 6;
constexpr double kProbeSide[kProbes] = {-1, -1, -1, 1, 1, 1};
constexpr double kProbeStep[kProbes] = {0, 1, 2, 0, 1, 2};
double probeDistance(const BodySpec& s, int k) { return kProbeSide[k] * (s.probeOffset() + kProbeStep[k] * s.probe_spacing); }
Extrapolation sideExtrapolation(const BodySpec& s, int side) {
  const double d[3] = {probeDistance(s, side * 3), probeDistance(s, side * 3 + 1), probeDistance(s, side * 3 + 2)};
  return quadraticAtZero(d);
}
}  // namespace

ImmersedBodies::ImmersedBodies(std::vector<BodySpec> bodies, const LatticeConfig& config) {
  grid_.nx = config.nx;
  grid_.ny = config.ny;
  grid_.periodic_x = config.boundaries.periodicX();
  grid_.periodic_y = config.boundaries.periodicY();
  thermal_lattice_ = config.thermal;
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    Body b;
    b.spec = std::move(bodies[i]);
    if (b.spec.name.empty()) b.spec.name = "body" + std::to_string(i);
    if (b.spec.heat_flux_dimensionless)
      b.spec.heat_flux = *b.spec.heat_flux_dimensionless * (config.tau_g - 0.5) / 3.0 / b.spec.diameter;  // q = k/D
    if (b.spec.reference_velocity == 0.0) {
      // Default U_inf for Cd and Cl: the inlet's velocity (the mean, 2/3 of the peak, if parabolic).
      for (Side side : kAllSides) {
        const FlowBoundary& fb = config.boundaries.flowAt(side);
        if (fb.kind != FlowBoundaryKind::VelocityInlet) continue;
        b.spec.reference_velocity = fb.velocity.norm() * (fb.parabolic ? 2.0 / 3.0 : 1.0);
        break;
      }
    }
    validateBodySpec(b.spec);
    if (b.spec.thermal != ThermalCondition::None && !config.thermal)
      throw std::runtime_error("body '" + b.spec.name + "' has a thermal condition but the case has no [heat]");
    b.internal = !b.spec.fluid_inside && (b.spec.internal_fluid == InternalFluid::On ||
                                          (b.spec.internal_fluid == InternalFluid::Auto && b.spec.moves()));
    any_thermal_body_ = any_thermal_body_ || b.spec.thermal != ThermalCondition::None;
    max_forcing_iterations_ = std::max(max_forcing_iterations_, b.spec.forcing_iterations);
    if (b.spec.thermal == ThermalCondition::Dirichlet)
      max_thermal_iterations_ = std::max(max_thermal_iterations_, b.spec.thermal_iterations);
    bodies_.push_back(std::move(b));
  }
  buildGeometry();
}

void ImmersedBodies::requireFields(LatticeConfig& config) const {
  if (bodies_.empty()) return;
  config.external_force_field = true;
  if (any_thermal_body_ && config.thermal) config.heat_source_field = true;
}

void ImmersedBodies::buildGeometry() {
  points_.clear();
  volume_.clear();
  target_.clear();
  body_of_.clear();
  for (std::size_t bi = 0; bi < bodies_.size(); ++bi) {
    Body& b = bodies_[bi];
    b.markers = circleMarkers(b.spec.position, b.spec.radius(), b.spec.marker_spacing, b.spec.fluid_inside);
    b.begin = points_.size();
    for (std::size_t l = 0; l < b.markers.size(); ++l) {
      points_.push_back(b.markers.position[l]);
      volume_.push_back(b.markers.volume);
      // U_l = U_c + omega x (X_l - X_c) (physics.md Sec. 3.1).
      target_.push_back(rigidVelocity(b.spec.velocity, b.spec.angular_velocity, b.markers.position[l] - b.spec.position));
      body_of_.push_back(static_cast<int>(bi));
    }
    b.end = points_.size();
  }
  marker_count_ = points_.size();
  // Neumann probes on both sides along the normal (physics.md Sec. 3.5 step 1).
  for (Body& b : bodies_) {
    b.probe_begin = points_.size();
    if (b.spec.thermal != ThermalCondition::Neumann) continue;
    for (std::size_t l = 0; l < b.markers.size(); ++l)
      for (int k = 0; k < kProbes; ++k)
        points_.push_back(b.markers.position[l] + probeDistance(b.spec, k) * b.markers.normal[l]);
  }
  // One operator for every body: supports that overlap share their nodes.
  // A body's kernel applies to its own points; mixed kernels need one operator each,
  // so for now every body must use the first body's kernel.
  if (!bodies_.empty()) {
    for (const Body& b : bodies_)
      if (b.spec.kernel != bodies_.front().spec.kernel)
        throw std::runtime_error("all bodies of a case must use the same delta kernel");
    op_.build(points_, marker_count_, bodies_.front().spec.kernel, grid_);
  }
  const std::size_t nb = op_.bandSize(), np = points_.size();
  band_rows_[0] = grid_.ny;
  band_rows_[1] = 0;
  for (std::size_t n : op_.nodes()) {
    const int y = static_cast<int>(n / (grid_.nx + 2)) - 1;
    band_rows_[0] = std::min(band_rows_[0], y);
    band_rows_[1] = std::max(band_rows_[1], y + 1);
  }
  if (nb == 0) band_rows_[0] = band_rows_[1] = 0;
  moments_.resize(nb);
  for (auto* v : {&rho_b_, &ux_b_, &uy_b_, &T_b_, &fx_b_, &fy_b_, &G_b_, &work_b_}) v->assign(nb, 0.0);
  for (auto* v : {&p_rho_, &p_a_, &p_b_, &p_T_, &surface_T_}) v->assign(np, 0.0);
  for (auto* v : {&spread_x_, &spread_y_, &spread_s_, &source_}) v->assign(marker_count_, 0.0);
  force_.assign(marker_count_, Eigen::Vector2d::Zero());
  for (Body& b : bodies_)
    if (b.internal) buildInterior(b);
}

void ImmersedBodies::buildInterior(Body& b) const {
  // Solid area fraction of each cell [x-1/2, x+1/2]^2 by 4x4 sub-sampling (physics.md Sec. 3.6(b)).
  b.inner_nodes.clear();
  b.inner_fraction.clear();
  b.inner_offset.clear();
  const double R = b.spec.radius();
  const Eigen::Vector2d c = b.spec.position;
  for (int y = static_cast<int>(std::floor(c.y() - R - 1)); y <= static_cast<int>(std::ceil(c.y() + R + 1)); ++y) {
    for (int x = static_cast<int>(std::floor(c.x() - R - 1)); x <= static_cast<int>(std::ceil(c.x() + R + 1)); ++x) {
      int inside = 0;
      for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i)
          if ((Eigen::Vector2d(x - 0.375 + 0.25 * i, y - 0.375 + 0.25 * j) - c).squaredNorm() < R * R) ++inside;
      if (inside == 0) continue;
      int xx = x, yy = y;
      if (grid_.periodic_x) xx = ((x % grid_.nx) + grid_.nx) % grid_.nx;
      if (grid_.periodic_y) yy = ((y % grid_.ny) + grid_.ny) % grid_.ny;
      if (xx < 0 || xx >= grid_.nx || yy < 0 || yy >= grid_.ny) continue;
      b.inner_nodes.push_back(grid_.index(xx, yy));
      b.inner_fraction.push_back(inside / 16.0);
      b.inner_offset.push_back(Eigen::Vector2d(x, y) - c);
    }
  }
}

void ImmersedBodies::beforeCollision(Lattice& lattice) {
  if (bodies_.empty()) return;
  if (!lattice.forceX()) throw std::runtime_error("immersed bodies: the lattice has no external force field");
  const std::size_t nb = op_.bandSize();
  // Predictor moments at the band (our fields were zeroed there after the last step).
  lattice.gatherMoments(op_.nodes().data(), nb, moments_.data());
  for (std::size_t s = 0; s < nb; ++s) {
    rho_b_[s] = moments_[s].rho;
    ux_b_[s] = moments_[s].ux;
    uy_b_[s] = moments_[s].uy;
    T_b_[s] = moments_[s].T;
  }
  // Our fields are zero outside the band rows: the kernel need not read them there.
  lattice.setFieldRows(band_rows_[0], band_rows_[1]);
  spread_heat_ = thermal_lattice_ && any_thermal_body_ && lattice.heatSource() != nullptr;
  if (spread_heat_) thermalForcing(lattice);
  velocityForcing(lattice);
}

void ImmersedBodies::thermalForcing(const Lattice& lattice) {
  const std::size_t nb = op_.bandSize(), np = points_.size();
  alpha_ = (lattice.config().tau_g - 0.5) / 3.0;  // alpha = c_s^2 (tau_g - 1/2) (physics.md Sec. 2.3)
  op_.interpolate(T_b_.data(), p_T_.data());  // T* at markers and probes
  std::vector<Extrapolation> inner_extrapolation;
  for (const Body& b : bodies_) inner_extrapolation.push_back(sideExtrapolation(b.spec, 0));
  for (const Body& b : bodies_) {
    const BodySpec& s = b.spec;
    for (std::size_t l = b.begin; l < b.end; ++l) {
      double S = 0.0;
      if (s.thermal == ThermalCondition::Dirichlet) {
        S = 2.0 * (s.temperature - p_T_[l]);  // S_l = 2 (T_w - T*_l)/dt, second-order pairing (Sec. 3.4)
      } else if (s.thermal == ThermalCondition::Neumann) {
        if (s.neumann_scheme == NeumannScheme::LineSource) {
          S = s.heat_flux;  // sigma = -alpha gamma_w = q (Sec. 3.5 step 5)
        } else {
          // sigma = alpha (dT/dn|- - gamma_w), gamma_w = -q/alpha, one-sided interior derivative
          // (Sec. 3.5 steps 2-3); with a = 0 this is (3 T^0 - 4 T^-1 + T^-2) / (2 h).
          const std::size_t p = b.probe_begin + kProbes * (l - b.begin);
          const Extrapolation& e = inner_extrapolation[&b - bodies_.data()];
          const double grad_in = e.slope[0] * p_T_[p] + e.slope[1] * p_T_[p + 1] + e.slope[2] * p_T_[p + 2];
          S = alpha_ * grad_in + s.heat_flux;
        }
      }
      source_[l] = S;
      spread_s_[l] = S * volume_[l];
    }
  }
  op_.spread(spread_s_.data(), G_b_.data());
  // Optional iterations of the Dirichlet correction (Wu, Cheng & Miller 2017 idea): re-interpolate
  // T = T* + G/2 and add 2 (T_w - T_l) until the slip is below the tolerance.
  for (int it = 1; it < max_thermal_iterations_; ++it) {
    for (std::size_t s = 0; s < nb; ++s) work_b_[s] = T_b_[s] + 0.5 * G_b_[s];
    op_.interpolate(work_b_.data(), p_a_.data(), 0, marker_count_);
    bool active = false;
    for (const Body& b : bodies_) {
      if (b.spec.thermal != ThermalCondition::Dirichlet || b.spec.thermal_iterations <= it) continue;
      double slip = 0.0;
      for (std::size_t l = b.begin; l < b.end; ++l) slip = std::max(slip, std::fabs(b.spec.temperature - p_a_[l]));
      if (slip <= b.spec.thermal_tolerance) continue;
      active = true;
      for (std::size_t l = b.begin; l < b.end; ++l) {
        source_[l] += 2.0 * (b.spec.temperature - p_a_[l]);
        spread_s_[l] = source_[l] * volume_[l];
      }
    }
    if (!active) break;
    op_.spread(spread_s_.data(), G_b_.data());
  }
  // Corrected temperature T = T* + G/2 (Sec. 2.9 step 3) at markers and probes, for diagnostics.
  for (std::size_t s = 0; s < nb; ++s) work_b_[s] = T_b_[s] + 0.5 * G_b_[s];
  op_.interpolate(work_b_.data(), surface_T_.data(), 0, np);

  double* heat = const_cast<Lattice&>(lattice).heatSource();
  const std::vector<std::size_t>& nodes = op_.nodes();
  double injected = 0.0;
  for (std::size_t s = 0; s < nb; ++s) {
    heat[nodes[s]] += G_b_[s];
    injected += G_b_[s];
  }
  heat_injected_ += injected;
  // The collision evaluates the buoyancy with the corrected T, so the velocity the kernel will
  // see is u* + b (G/2) / (2 rho): include it in the predictor the velocity forcing corrects.
  const Eigen::Vector2d buoy = lattice.config().buoyancy;
  if (buoy.squaredNorm() > 0.0) {
    for (std::size_t s = 0; s < nb; ++s) {
      const double k = 0.25 * G_b_[s] / rho_b_[s];
      ux_b_[s] += buoy.x() * k;
      uy_b_[s] += buoy.y() * k;
    }
  }
}

void ImmersedBodies::velocityForcing(const Lattice& lattice) {
  const std::size_t nb = op_.bandSize(), M = marker_count_;
  op_.interpolate(rho_b_.data(), p_rho_.data(), 0, M);
  op_.interpolate(ux_b_.data(), p_a_.data(), 0, M);
  op_.interpolate(uy_b_.data(), p_b_.data(), 0, M);
  // F_l = 2 rho_l (U_l - U*_l)/dt (physics.md Sec. 3.3; the 2 from the half-force velocity).
  for (std::size_t l = 0; l < M; ++l) {
    force_[l] = 2.0 * p_rho_[l] * (target_[l] - Eigen::Vector2d(p_a_[l], p_b_[l]));
    spread_x_[l] = force_[l].x() * volume_[l];
    spread_y_[l] = force_[l].y() * volume_[l];
  }
  op_.spread(spread_x_.data(), fx_b_.data());
  op_.spread(spread_y_.data(), fy_b_.data());
  // Multi-direct forcing (Wang, Fan & Luo 2008): u = u* + f/(2 rho), re-interpolate, add the
  // force that removes the remaining slip. The last interpolation measures the slip.
  std::vector<int> used(bodies_.size(), 1);
  for (int it = 1;; ++it) {
    for (std::size_t s = 0; s < nb; ++s) work_b_[s] = ux_b_[s] + 0.5 * fx_b_[s] / rho_b_[s];
    op_.interpolate(work_b_.data(), p_a_.data(), 0, M);
    for (std::size_t s = 0; s < nb; ++s) work_b_[s] = uy_b_[s] + 0.5 * fy_b_[s] / rho_b_[s];
    op_.interpolate(work_b_.data(), p_b_.data(), 0, M);
    bool active = false;
    for (std::size_t bi = 0; bi < bodies_.size(); ++bi) {
      Body& b = bodies_[bi];
      double slip = 0.0;
      for (std::size_t l = b.begin; l < b.end; ++l)
        slip = std::max(slip, (target_[l] - Eigen::Vector2d(p_a_[l], p_b_[l])).norm());
      b.diag.velocity_slip_max = slip;
      b.diag.forcing_iterations_used = used[bi];
      if (it >= b.spec.forcing_iterations || slip <= b.spec.forcing_tolerance) continue;
      active = true;
      ++used[bi];
      for (std::size_t l = b.begin; l < b.end; ++l) {
        force_[l] += 2.0 * p_rho_[l] * (target_[l] - Eigen::Vector2d(p_a_[l], p_b_[l]));
        spread_x_[l] = force_[l].x() * volume_[l];
        spread_y_[l] = force_[l].y() * volume_[l];
      }
    }
    if (!active || it >= max_forcing_iterations_) break;
    op_.spread(spread_x_.data(), fx_b_.data());
    op_.spread(spread_y_.data(), fy_b_.data());
  }
  Lattice& lat = const_cast<Lattice&>(lattice);
  double* fx = lat.forceX();
  double* fy = lat.forceY();
  const std::vector<std::size_t>& nodes = op_.nodes();
  for (std::size_t s = 0; s < nb; ++s) {
    fx[nodes[s]] += fx_b_[s];
    fy[nodes[s]] += fy_b_[s];
  }
}

void ImmersedBodies::afterStep(Lattice& lattice) {
  if (bodies_.empty()) return;
  // Clear what we spread (the next predictor must not contain it).
  const std::vector<std::size_t>& nodes = op_.nodes();
  double* fx = lattice.forceX();
  double* fy = lattice.forceY();
  double* heat = spread_heat_ ? lattice.heatSource() : nullptr;
  for (std::size_t n : nodes) {
    fx[n] = 0.0;
    fy[n] = 0.0;
    if (heat) heat[n] = 0.0;
  }
  ++steps_;
  updateDiagnostics(lattice);
  // Prescribed translation: X_c += U_c dt, then the markers and supports move with it.
  bool moved = false;
  for (Body& b : bodies_) {
    if (!b.spec.moves()) continue;
    b.spec.position += b.spec.velocity;
    moved = true;
  }
  if (moved) buildGeometry();
}

void ImmersedBodies::completeMoments(MacroFields& m) const {
  if (bodies_.empty() || steps_ == 0 || m.ux.empty()) return;
  // Band slots hold padded indices (y + 1) (nx + 2) + (x + 1); the fields here are interior.
  const std::vector<std::size_t>& nodes = op_.nodes();
  const std::size_t row = static_cast<std::size_t>(m.nx) + 2;
  const bool heat = spread_heat_ && !m.temperature.empty();
  for (std::size_t s = 0; s < nodes.size(); ++s) {
    const std::size_t i = m.index(static_cast<int>(nodes[s] % row) - 1, static_cast<int>(nodes[s] / row) - 1);
    m.ux[i] += 0.5 * fx_b_[s] / m.density[i];
    m.uy[i] += 0.5 * fy_b_[s] / m.density[i];
    if (heat) m.temperature[i] += 0.5 * G_b_[s];
  }
}

void ImmersedBodies::updateDiagnostics(const Lattice& lattice) {
  std::vector<NodeMoments> inner;
  for (Body& b : bodies_) {
    BodyDiagnostics& d = b.diag;
    const BodySpec& s = b.spec;
    // IB reaction on the body: -sum F_l dV_l and -sum r x F_l dV_l (physics.md Sec. 3.6).
    d.force_ib.setZero();
    d.torque_ib = 0.0;
    double heat = 0.0;
    for (std::size_t l = b.begin; l < b.end; ++l) {
      d.force_ib -= force_[l] * volume_[l];
      d.torque_ib -= cross(points_[l] - s.position, force_[l]) * volume_[l];
      heat += source_[l] * volume_[l];
    }
    d.force = d.force_ib;
    d.torque = d.torque_ib;
    d.heat_rate = spread_heat_ ? heat : 0.0;
    d.surface_heat_rate = d.heat_rate;
    // Fluid inside the body: F_hyd = F_IB + d/dt sum phi_s rho u (Kempe & Froehlich 2012, Sec. 3.6(b)).
    if (b.internal && !b.inner_nodes.empty()) {
      inner.resize(b.inner_nodes.size());
      lattice.gatherMoments(b.inner_nodes.data(), b.inner_nodes.size(), inner.data());
      Eigen::Vector2d P = Eigen::Vector2d::Zero();
      double L = 0.0, H = 0.0;
      for (std::size_t k = 0; k < inner.size(); ++k) {
        const Eigen::Vector2d ru = inner[k].rho * Eigen::Vector2d(inner[k].ux, inner[k].uy);
        P += b.inner_fraction[k] * ru;
        L += b.inner_fraction[k] * cross(b.inner_offset[k], ru);
        H += b.inner_fraction[k] * inner[k].T;
      }
      if (b.have_previous) {
        d.force += P - b.momentum;
        d.torque += L - b.angular_momentum;
        if (spread_heat_) d.surface_heat_rate -= H - b.heat;
      }
      b.momentum = P;
      b.angular_momentum = L;
      b.heat = H;
      b.have_previous = true;
    }
    const double U = s.reference_velocity;
    d.cd = U != 0.0 ? d.force.x() / (0.5 * U * U * s.diameter) : kNaN;  // rho_ref = 1 (lattice)
    d.cl = U != 0.0 ? d.force.y() / (0.5 * U * U * s.diameter) : kNaN;

    if (!spread_heat_ || s.thermal == ThermalCondition::None) continue;
    const std::size_t n = b.end - b.begin;
    double Tsum = 0.0, Nsum = 0.0, gsum = 0.0, gerr = 0.0, Tmax = -1e300, slip = 0.0;
    const double dT_ref = s.temperature - s.reference_temperature;
    d.gradient_prescribed = s.thermal == ThermalCondition::Neumann ? -s.heat_flux / alpha_ : 0.0;
    for (std::size_t l = b.begin; l < b.end; ++l) {
      double Tl = surface_T_[l];
      double grad = kNaN;
      if (s.thermal == ThermalCondition::Neumann) {
        // Fluid side: T_w and dT/dn|+ extrapolated from the probes beyond the smeared interface
        // (Sec. 3.5 steps 4 and 6).
        const std::size_t p = b.probe_begin + kProbes * (l - b.begin) + 3;
        const Extrapolation e = sideExtrapolation(s, 1);
        Tl = e.value[0] * surface_T_[p] + e.value[1] * surface_T_[p + 1] + e.value[2] * surface_T_[p + 2];
        grad = e.slope[0] * surface_T_[p] + e.slope[1] * surface_T_[p + 1] + e.slope[2] * surface_T_[p + 2];
      }
      Tsum += Tl;
      if (Tl > Tmax) {
        Tmax = Tl;
        d.hottest_angle_deg = b.markers.angle[l - b.begin] * 180.0 / std::numbers::pi;
      }
      if (s.thermal == ThermalCondition::Dirichlet) {
        // Local Nu = q_l D / (k (T_w - T_inf)), q_l = S_l dV_l / ds, k = alpha (rho c_p = 1) (Sec. 3.4).
        Nsum += source_[l] * volume_[l] / b.markers.arc * s.diameter / (alpha_ * dT_ref);
        slip = std::max(slip, std::fabs(s.temperature - Tl));
      } else {
        gsum += grad;
        gerr = std::max(gerr, std::fabs(grad - d.gradient_prescribed));
        Nsum += s.heat_flux * s.diameter / (alpha_ * (Tl - s.reference_temperature));
      }
    }
    d.surface_temperature = Tsum / n;
    d.nusselt = Nsum / n;
    d.temperature_slip_max = slip;
    if (s.thermal == ThermalCondition::Neumann) {
      d.nusselt_mean_temperature = s.heat_flux * s.diameter / (alpha_ * (d.surface_temperature - s.reference_temperature));
      d.gradient_achieved = gsum / n;
      d.gradient_error_max = gerr;
    } else {
      d.nusselt_mean_temperature = d.nusselt;
    }
  }
}

std::vector<SurfacePoint> ImmersedBodies::surface(std::size_t bi) const {
  const Body& b = bodies_[bi];
  const BodySpec& s = b.spec;
  std::vector<SurfacePoint> out;
  for (std::size_t l = b.begin; l < b.end; ++l) {
    const std::size_t k = l - b.begin;
    SurfacePoint p;
    p.angle_deg = b.markers.angle[k] * 180.0 / std::numbers::pi;
    p.position = points_[l];
    p.normal = b.markers.normal[k];
    p.force_density = force_[l];
    if (spread_heat_ && s.thermal != ThermalCondition::None) {
      p.heat_flux = source_[l] * volume_[l] / b.markers.arc;
      p.temperature = surface_T_[l];
      if (s.thermal == ThermalCondition::Dirichlet) {
        p.nusselt = p.heat_flux * s.diameter / (alpha_ * (s.temperature - s.reference_temperature));
        p.temperature_extrapolated = kNaN;
        p.gradient = kNaN;
      } else {
        const std::size_t q = b.probe_begin + kProbes * k + 3;
        const Extrapolation e = sideExtrapolation(s, 1);
        p.heat_flux = s.heat_flux;
        p.temperature_extrapolated =
            e.value[0] * surface_T_[q] + e.value[1] * surface_T_[q + 1] + e.value[2] * surface_T_[q + 2];
        p.gradient = e.slope[0] * surface_T_[q] + e.slope[1] * surface_T_[q + 1] + e.slope[2] * surface_T_[q + 2];
        p.nusselt = s.heat_flux * s.diameter / (alpha_ * (p.temperature_extrapolated - s.reference_temperature));
      }
    }
    out.push_back(p);
  }
  return out;
}

void ImmersedBodies::diagnostics(const Lattice& lattice, std::map<std::string, double>& out) const {
  (void)lattice;
  for (const Body& b : bodies_) {
    const std::string k = b.spec.name + ".";
    const BodyDiagnostics& d = b.diag;
    out[k + "fx"] = d.force.x();
    out[k + "fy"] = d.force.y();
    out[k + "torque"] = d.torque;
    if (b.spec.reference_velocity != 0.0) {
      out[k + "cd"] = d.cd;
      out[k + "cl"] = d.cl;
    }
    out[k + "velocity_slip"] = d.velocity_slip_max;
    if (!spread_heat_ || b.spec.thermal == ThermalCondition::None) continue;
    out[k + "heat_rate"] = d.heat_rate;
    out[k + "nusselt"] = d.nusselt;
    out[k + "surface_temperature"] = d.surface_temperature;
    if (b.spec.thermal == ThermalCondition::Dirichlet) {
      out[k + "temperature_slip"] = d.temperature_slip_max;
    } else {
      out[k + "nusselt_mean_temperature"] = d.nusselt_mean_temperature;
      out[k + "gradient_prescribed"] = d.gradient_prescribed;
      out[k + "gradient_achieved"] = d.gradient_achieved;
      out[k + "gradient_error_max"] = d.gradient_error_max;
      out[k + "hottest_angle_deg"] = d.hottest_angle_deg;
    }
  }
}

void ImmersedBodies::fillSnapshot(Snapshot& snapshot) const {
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    const Body& b = bodies_[i];
    ParticleSnapshot p;
    p.id = static_cast<int>(i);
    p.position = b.spec.position;
    p.velocity = b.spec.velocity;
    p.angular_velocity = b.spec.angular_velocity;
    p.radius = b.spec.radius();
    p.temperature = b.spec.thermal == ThermalCondition::Dirichlet ? b.spec.temperature : b.diag.surface_temperature;
    p.heat_rate = b.diag.heat_rate;
    p.fixed = true;  // held or prescribed, not free
    snapshot.particles.push_back(p);
  }
}

void ImmersedBodies::writeFinalOutputs(const Lattice& lattice, const std::string& out_dir) const {
  (void)lattice;
  namespace fs = std::filesystem;
  fs::create_directories(out_dir);
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    const Body& b = bodies_[i];
    std::ostringstream os;
    os << std::setprecision(10);
    os << "# body " << b.spec.name << ", thermal " << thermalConditionName(b.spec.thermal) << ", step " << steps_
       << "; angle counter-clockwise from +x (180 = upstream side for flow along +x); lattice units\n";
    os << "marker,angle_deg,x,y,normal_x,normal_y,force_x,force_y,heat_flux,temperature,temperature_extrapolated,"
          "gradient_achieved,gradient_prescribed,nusselt\n";
    const std::vector<SurfacePoint> pts = surface(i);
    for (std::size_t k = 0; k < pts.size(); ++k) {
      const SurfacePoint& p = pts[k];
      os << k << ',' << p.angle_deg << ',' << p.position.x() << ',' << p.position.y() << ',' << p.normal.x() << ','
         << p.normal.y() << ',' << p.force_density.x() << ',' << p.force_density.y() << ',' << p.heat_flux << ','
         << p.temperature << ',' << p.temperature_extrapolated << ',' << p.gradient << ','
         << b.diag.gradient_prescribed << ',' << p.nusselt << '\n';
    }
    writeFileAtomically(fs::path(out_dir) / (b.spec.name + "_surface.csv"), os.str());
  }
}

}  // namespace thermosed::ibm
