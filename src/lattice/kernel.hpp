#pragma once
// Fused collide-and-stream for D2Q9 f (and g), in-place AA streaming, lattice units.
// Collision is TRT (BGK when omega_minus == omega_plus) with Guo forcing
// (physics.md Sec. 2.2, Guo, Zheng & Shi 2002 PRE 65:046308 Eq. 20) and the
// second-order heat-source pairing T = sum g + G/2 (physics.md Sec. 2.3).
// Populations are stored shifted by their rest equilibrium (f - w, g - w T0) so
// that float storage keeps its precision.
#include <cstddef>

#include "lattice/d2q9.hpp"

namespace thermosed::kernel {

struct Params {
  int nx, ny, stride;
  std::size_t n;  // padded node count = size of one population array
  double omega_plus_f, omega_minus_f;
  double omega_plus_g, omega_minus_g;
  double body_x, body_y;        // uniform force density
  double buoyancy_x, buoyancy_y;  // F_buoy = buoyancy * (T - T0)
  double T0;
};

template <class Real, bool Odd, bool Thermal, bool ExtForce, bool HeatSource>
void collideStream(Real* __restrict f, Real* __restrict g, const double* __restrict fx_ext,
                   const double* __restrict fy_ext, const double* __restrict heat, const Params& p) {
  using R = Real;
  const std::size_t N = p.n;
  const int S = p.stride;
  // Neighbour offsets in the padded grid.
  const std::ptrdiff_t off[9] = {0, 1, S, -1, -S, 1 + S, -1 + S, -1 - S, 1 - S};
  const R wp_f = R(p.omega_plus_f), wm_f = R(p.omega_minus_f);
  const R wp_g = R(p.omega_plus_g), wm_g = R(p.omega_minus_g);
  const R sp_f = R(1) - wp_f * R(0.5), sm_f = R(1) - wm_f * R(0.5);
  const R sp_g = R(1) - wp_g * R(0.5);
  const R bx = R(p.body_x), by = R(p.body_y), ax = R(p.buoyancy_x), ay = R(p.buoyancy_y);
  const R T0 = R(p.T0);
  constexpr R w0 = R(4.0 / 9), w1 = R(1.0 / 9), w5 = R(1.0 / 36);

  // Read slot of population i at node n, and write slot of its post-collision value.
  auto rd = [&](int i, std::size_t n) -> std::size_t {
    if constexpr (Odd) return static_cast<std::size_t>(d2q9::opposite[i]) * N + n - off[i];
    else return static_cast<std::size_t>(i) * N + n;
  };
  auto wr = [&](int i, std::size_t n) -> std::size_t {
    if constexpr (Odd) return static_cast<std::size_t>(i) * N + n + off[i];
    else return static_cast<std::size_t>(d2q9::opposite[i]) * N + n;
  };

  // Small lattices stay on one thread: fork/join would cost more than the work.
  const bool threaded = static_cast<long>(p.nx) * p.ny >= 32768;
#pragma omp parallel for schedule(static) if (threaded)
  for (int y = 1; y <= p.ny; ++y) {
    const std::size_t row = static_cast<std::size_t>(y) * S;
#pragma omp simd
    for (int x = 1; x <= p.nx; ++x) {
      const std::size_t n = row + x;
      const R f0 = f[rd(0, n)], f1 = f[rd(1, n)], f2 = f[rd(2, n)], f3 = f[rd(3, n)], f4 = f[rd(4, n)];
      const R f5 = f[rd(5, n)], f6 = f[rd(6, n)], f7 = f[rd(7, n)], f8 = f[rd(8, n)];
      const R rho = R(1) + ((f0 + f1) + (f2 + f3)) + ((f4 + f5) + (f6 + f7)) + f8;
      const R jx = (f1 - f3) + (f5 - f6) + (f8 - f7);
      const R jy = (f2 - f4) + (f5 - f7) + (f6 - f8);

      R Fx = bx, Fy = by;
      R T = T0, g0 = 0, g1 = 0, g2 = 0, g3 = 0, g4 = 0, g5 = 0, g6 = 0, g7 = 0, g8 = 0, G = 0;
      if constexpr (Thermal) {
        g0 = g[rd(0, n)]; g1 = g[rd(1, n)]; g2 = g[rd(2, n)]; g3 = g[rd(3, n)]; g4 = g[rd(4, n)];
        g5 = g[rd(5, n)]; g6 = g[rd(6, n)]; g7 = g[rd(7, n)]; g8 = g[rd(8, n)];
        if constexpr (HeatSource) G = R(heat[n]);
        const R dT = ((g0 + g1) + (g2 + g3)) + ((g4 + g5) + (g6 + g7)) + g8 + R(0.5) * G;
        T = T0 + dT;
        Fx += ax * dT;
        Fy += ay * dT;
      }
      if constexpr (ExtForce) {
        Fx += R(fx_ext[n]);
        Fy += R(fy_ext[n]);
      }
      const R inv_rho = R(1) / rho;
      const R ux = (jx + R(0.5) * Fx) * inv_rho;
      const R uy = (jy + R(0.5) * Fy) * inv_rho;
      const R usq15 = R(1.5) * (ux * ux + uy * uy);
      const R uF3 = R(3) * (ux * Fx + uy * Fy);

      // Rest population: symmetric only.
      {
        const R eq = w0 * (rho - R(1)) - w0 * rho * usq15;
        f[wr(0, n)] = f0 - wp_f * (f0 - eq) - sp_f * w0 * uF3;
      }
      // One (i, opposite) pair along lattice direction (cx, cy) with weight w.
      auto pair = [&](int i, int j, R fi, R fj, R cu, R cF, R w) {
        const R eq_sym = w * (rho - R(1)) + w * rho * (R(4.5) * cu * cu - usq15);
        const R eq_anti = w * rho * R(3) * cu;
        const R sym = R(0.5) * (fi + fj), anti = R(0.5) * (fi - fj);
        const R src_sym = w * (R(9) * cu * cF - uF3), src_anti = w * R(3) * cF;
        const R post_sym = sym - wp_f * (sym - eq_sym) + sp_f * src_sym;
        const R post_anti = anti - wm_f * (anti - eq_anti) + sm_f * src_anti;
        f[wr(i, n)] = post_sym + post_anti;
        f[wr(j, n)] = post_sym - post_anti;
      };
      pair(1, 3, f1, f3, ux, Fx, w1);
      pair(2, 4, f2, f4, uy, Fy, w1);
      pair(5, 7, f5, f7, ux + uy, Fx + Fy, w5);
      pair(6, 8, f6, f8, uy - ux, Fy - Fx, w5);

      if constexpr (Thermal) {
        const R dT = T - T0;
        const R srcG = sp_g * G;
        {
          const R eq = w0 * dT - w0 * T * usq15;
          g[wr(0, n)] = g0 - wp_g * (g0 - eq) + srcG * w0;
        }
        auto tpair = [&](int i, int j, R gi, R gj, R cu, R w) {
          const R eq_sym = w * dT + w * T * (R(4.5) * cu * cu - usq15);
          const R eq_anti = w * T * R(3) * cu;
          const R sym = R(0.5) * (gi + gj), anti = R(0.5) * (gi - gj);
          const R post_sym = sym - wp_g * (sym - eq_sym) + srcG * w;
          const R post_anti = anti - wm_g * (anti - eq_anti);
          g[wr(i, n)] = post_sym + post_anti;
          g[wr(j, n)] = post_sym - post_anti;
        };
        tpair(1, 3, g1, g3, ux, w1);
        tpair(2, 4, g2, g4, uy, w1);
        tpair(5, 7, g5, g7, ux + uy, w5);
        tpair(6, 8, g6, g8, uy - ux, w5);
      }
    }
  }
}

}  // namespace thermosed::kernel
