#include "lattice/fields.hpp"

namespace thermosed {

void computeVorticity(MacroFields& m) {
  const int nx = m.nx, ny = m.ny;
  m.vorticity.assign(static_cast<std::size_t>(nx) * ny, 0.0);
  // Central differences inside, one-sided at the domain edges (second order both).
  auto ddx = [&](const std::vector<double>& a, int x, int y) {
    if (nx < 3) return 0.0;
    if (x == 0) return (-3 * a[m.index(0, y)] + 4 * a[m.index(1, y)] - a[m.index(2, y)]) / 2;
    if (x == nx - 1) return (3 * a[m.index(x, y)] - 4 * a[m.index(x - 1, y)] + a[m.index(x - 2, y)]) / 2;
    return (a[m.index(x + 1, y)] - a[m.index(x - 1, y)]) / 2;
  };
  auto ddy = [&](const std::vector<double>& a, int x, int y) {
    if (ny < 3) return 0.0;
    if (y == 0) return (-3 * a[m.index(x, 0)] + 4 * a[m.index(x, 1)] - a[m.index(x, 2)]) / 2;
    if (y == ny - 1) return (3 * a[m.index(x, y)] - 4 * a[m.index(x, y - 1)] + a[m.index(x, y - 2)]) / 2;
    return (a[m.index(x, y + 1)] - a[m.index(x, y - 1)]) / 2;
  };
#pragma omp parallel for schedule(static) if (static_cast<long>(nx) * ny >= 32768)
  for (int y = 0; y < ny; ++y)
    for (int x = 0; x < nx; ++x) m.vorticity[m.index(x, y)] = ddx(m.uy, x, y) - ddy(m.ux, x, y);
}

}  // namespace thermosed
