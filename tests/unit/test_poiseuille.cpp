// Body-force-driven Poiseuille flow between half-way bounce-back walls.
// Analytic: u(y) = G y (H - y) / (2 rho nu), walls at y = 0 and H (physics.md Sec. 6.1).
#include <gtest/gtest.h>

#include <cmath>

#include "lattice/lattice.hpp"

using namespace thermosed;

namespace {

double poiseuilleL2(int H, double tau, Collision c, Precision prec = Precision::Double, long steps = 0) {
  LatticeConfig cfg;
  cfg.nx = 4;
  cfg.ny = H;
  cfg.tau_f = tau;
  cfg.collision = c;
  cfg.precision = prec;
  const double nu = (tau - 0.5) / 3.0;
  const double umax = 0.02;
  const double G = 8.0 * nu * umax / (H * H);
  cfg.body_force = Eigen::Vector2d(G, 0.0);
  cfg.boundaries.flowAt(Side::Left).kind = FlowBoundaryKind::Periodic;
  cfg.boundaries.flowAt(Side::Right).kind = FlowBoundaryKind::Periodic;
  auto lat = Lattice::create(cfg);
  lat->initialize([](int, int) { return NodeMoments{}; });
  if (steps == 0) steps = static_cast<long>(20.0 * H * H / nu);  // ~ several viscous times
  lat->advance(static_cast<int>(steps));
  MacroFields m;
  lat->computeMoments(m);
  double num = 0, den = 0;
  for (int y = 0; y < H; ++y) {
    const double yy = y + 0.5;
    const double exact = G * yy * (H - yy) / (2.0 * nu);
    const double e = m.ux[m.index(1, y)] - exact;
    num += e * e;
    den += exact * exact;
  }
  return std::sqrt(num / den);
}

}  // namespace

TEST(Poiseuille, BgkAtMagicTauBelow1e3) {
  // He, Zou, Luo & Dembo 1997: BGK bounce-back is exact-ish at tau = 1/2 + sqrt(3/16).
  EXPECT_LT(poiseuilleL2(32, 0.5 + std::sqrt(3.0 / 16.0), Collision::BGK), 1e-3);
}

TEST(Poiseuille, TrtMagicExactToRoundOff) {
  // Ginzburg 2008: TRT with Lambda = 3/16 places the bounce-back wall exactly half-way.
  EXPECT_LT(poiseuilleL2(32, 0.8, Collision::TRT), 1e-10);
}

TEST(Poiseuille, SecondOrderConvergence) {
  const double tau = 0.8;
  const double e16 = poiseuilleL2(16, tau, Collision::BGK), e32 = poiseuilleL2(32, tau, Collision::BGK),
               e64 = poiseuilleL2(64, tau, Collision::BGK);
  const double order1 = std::log2(e16 / e32), order2 = std::log2(e32 / e64);
  EXPECT_GT(order1, 1.8);
  EXPECT_LT(order1, 2.2);
  EXPECT_GT(order2, 1.8);
  EXPECT_LT(order2, 2.2);
}
