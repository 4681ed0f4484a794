#include "sim/field_diagnostics.hpp"

#include <algorithm>
#include <cmath>

namespace thermosed {

void addFieldDiagnostics(const MacroFields& m, const LatticeConfig& cfg, const DiagnosticScales& s,
                         std::map<std::string, double>& out) {
  const std::size_t n = m.density.size();
  double mass = 0, ke = 0, umax2 = 0, tsum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double u2 = m.ux[i] * m.ux[i] + m.uy[i] * m.uy[i];
    mass += m.density[i];
    ke += 0.5 * m.density[i] * u2;
    umax2 = std::max(umax2, u2);
    if (!m.temperature.empty()) tsum += m.temperature[i];
  }
  out["max_speed"] = std::sqrt(umax2);
  out["max_mach"] = std::sqrt(3.0 * umax2);  // u / c_s with c_s = 1/sqrt(3)
  out["mass"] = mass;
  out["kinetic_energy"] = ke;
  if (m.temperature.empty()) return;
  out["mean_temperature"] = tsum / static_cast<double>(n);

  for (Side side : kAllSides) {
    const ThermalBoundary& tb = cfg.boundaries.thermalAt(side);
    if (tb.kind != ThermalBoundaryKind::FixedTemperature) continue;
    const bool vertical = side == Side::Left || side == Side::Right;
    const int count = vertical ? m.ny : m.nx;
    double sum = 0;
    for (int k = 0; k < count; ++k) {
      auto at = [&](int layer) {
        const int x = vertical ? (side == Side::Left ? layer : m.nx - 1 - layer) : k;
        const int y = vertical ? k : (side == Side::Bottom ? layer : m.ny - 1 - layer);
        return m.temperature[m.index(x, y)];
      };
      sum += -wallNormalGradient(tb.temperature, at(0), at(1));  // heat flux into the fluid per unit conductivity
    }
    out["nusselt_" + sideName(side)] = sum / count * s.length / s.temperature_difference;
  }
}

}  // namespace thermosed
