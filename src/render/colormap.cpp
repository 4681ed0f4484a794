#include "render/colormap.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace thermosed {
namespace {

struct Stop {
  double t, r, g, b;
};

// Nine samples of each matplotlib map are enough: linear interpolation between them
// stays within 1/255 of the full 256-entry tables.
constexpr Stop kInferno[] = {{0.000, 0.001, 0.000, 0.014}, {0.125, 0.125, 0.047, 0.290}, {0.250, 0.341, 0.062, 0.429},
                             {0.375, 0.533, 0.134, 0.416}, {0.500, 0.735, 0.216, 0.330}, {0.625, 0.902, 0.361, 0.188},
                             {0.750, 0.978, 0.557, 0.035}, {0.875, 0.973, 0.780, 0.200}, {1.000, 0.988, 0.998, 0.645}};
constexpr Stop kViridis[] = {{0.000, 0.267, 0.005, 0.329}, {0.125, 0.283, 0.141, 0.458}, {0.250, 0.229, 0.322, 0.546},
                             {0.375, 0.173, 0.449, 0.558}, {0.500, 0.128, 0.567, 0.551}, {0.625, 0.153, 0.680, 0.504},
                             {0.750, 0.369, 0.789, 0.383}, {0.875, 0.678, 0.864, 0.190}, {1.000, 0.993, 0.906, 0.144}};
constexpr Stop kCoolWarm[] = {{0.000, 0.230, 0.299, 0.754}, {0.125, 0.375, 0.498, 0.917}, {0.250, 0.552, 0.690, 0.996},
                              {0.375, 0.717, 0.814, 0.960}, {0.500, 0.865, 0.865, 0.865}, {0.625, 0.957, 0.770, 0.678},
                              {0.750, 0.958, 0.604, 0.482}, {0.875, 0.869, 0.378, 0.302}, {1.000, 0.706, 0.016, 0.150}};

template <size_t N>
std::array<double, 3> interpolate(const Stop (&stops)[N], double t) {
  t = std::clamp(std::isnan(t) ? 0.0 : t, 0.0, 1.0);
  size_t k = 1;
  while (k + 1 < N && stops[k].t < t) ++k;
  const Stop& a = stops[k - 1];
  const Stop& b = stops[k];
  const double u = (t - a.t) / (b.t - a.t);
  return {a.r + u * (b.r - a.r), a.g + u * (b.g - a.g), a.b + u * (b.b - a.b)};
}

}  // namespace

std::array<double, 3> colorAt(ColorMap map, double t) {
  switch (map) {
    case ColorMap::Inferno: return interpolate(kInferno, t);
    case ColorMap::Viridis: return interpolate(kViridis, t);
    case ColorMap::CoolWarm: return interpolate(kCoolWarm, t);
    case ColorMap::Grayscale: {
      const double g = std::clamp(std::isnan(t) ? 0.0 : t, 0.0, 1.0);
      return {g, g, g};
    }
  }
  return {0, 0, 0};
}

std::array<int, 3> colorAt8(ColorMap map, double t) {
  const auto c = colorAt(map, t);
  return {static_cast<int>(std::lround(c[0] * 255)), static_cast<int>(std::lround(c[1] * 255)),
          static_cast<int>(std::lround(c[2] * 255))};
}

ColorMap colorMapFromName(const std::string& name) {
  if (name == "inferno") return ColorMap::Inferno;
  if (name == "viridis") return ColorMap::Viridis;
  if (name == "coolwarm") return ColorMap::CoolWarm;
  if (name == "grayscale") return ColorMap::Grayscale;
  throw std::invalid_argument("unknown colour map \"" + name + "\" (inferno, viridis, coolwarm, grayscale)");
}

ColorMap defaultColorMap(const std::string& field) {
  return field == "temperature" ? ColorMap::Inferno : field == "speed" ? ColorMap::Viridis : ColorMap::CoolWarm;
}

}  // namespace thermosed
