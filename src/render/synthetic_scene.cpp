#include "render/synthetic_scene.hpp"

#include <cmath>
#include <numbers>

namespace thermosed {

Snapshot syntheticSnapshot(int nx, int ny, int particles, int trail, double phase, long step) {
  constexpr double pi = std::numbers::pi;
  Snapshot s;
  s.case_name = "synthetic";
  s.step = step;
  s.dx = 1e-3;
  s.dt = 1e-3;
  s.time = step * s.dt;
  s.nx = nx;
  s.ny = ny;
  s.thermal = true;
  s.temperature_unit.push_back('K');  // not = "K": GCC 12 -O3 reports a false -Wrestrict
  const size_t n = static_cast<size_t>(nx) * ny;
  s.density.assign(n, 1.0);
  s.ux.resize(n);
  s.uy.resize(n);
  s.temperature.resize(n);
  s.vorticity.resize(n);
  // Rayleigh-Benard-like rolls from a stream function psi = A sin(k x) sin(pi y / H).
  const double A = 2.0, kx = 3.0 * pi / nx, ky = pi / ny;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const size_t k = static_cast<size_t>(j) * nx + i;
      const double sx = std::sin(kx * i + phase), cx = std::cos(kx * i + phase);
      const double sy = std::sin(ky * j), cy = std::cos(ky * j);
      s.ux[k] = A * ky * sx * cy;
      s.uy[k] = -A * kx * cx * sy;
      s.vorticity[k] = A * (kx * kx + ky * ky) * sx * sy;
      const double y = double(j) / (ny - 1);
      s.temperature[k] = 300.0 + 10.0 * (1.0 - y) + 4.0 * cx * sy + 0.6 * std::sin(9 * kx * i) * sy * sy;
    }
  const int cols = std::max(1, static_cast<int>(std::sqrt(particles * double(nx) / ny)));
  for (int p = 0; p < particles; ++p) {
    ParticleSnapshot q;
    q.id = p;
    const int ci = p % cols, cj = p / cols;
    const int rows = (particles + cols - 1) / cols;
    const double cxp = (ci + 0.5) * nx / cols, cyp = (cj + 0.5) * ny / rows;
    const double orbit = 0.35 * std::min(double(nx) / cols, double(ny) / rows);
    const double a = phase * (1.0 + 0.3 * (p % 5)) + p;
    q.position = {cxp + orbit * std::cos(a), cyp + orbit * std::sin(a)};
    q.velocity = {-orbit * std::sin(a) * 0.01, orbit * std::cos(a) * 0.01};
    q.radius = 2.0 + (p % 4);
    q.temperature = 300.0 + 10.0 * (p % 7) / 6.0;
    q.heat_rate = std::sin(0.7 * p);
    q.fixed = (p % 50 == 0);
    s.particles.push_back(q);
    std::vector<Eigen::Vector2d> path;
    path.reserve(trail);
    for (int k = 0; k < trail; ++k) {
      const double b = a - (trail - 1 - k) * 0.02;
      path.emplace_back(cxp + orbit * std::cos(b), cyp + orbit * std::sin(b));
    }
    s.trajectories.push_back(std::move(path));
  }
  return s;
}

}  // namespace thermosed
