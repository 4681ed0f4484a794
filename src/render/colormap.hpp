#pragma once
// The colour maps of the renderer, as plain functions so that tests and the GUI can
// compute exactly the colour a value is drawn in. No VTK here.
#include <array>
#include <string>

namespace thermosed {

enum class ColorMap {
  Inferno,   // temperature: perceptually uniform, dark = cold, bright = hot
  Viridis,   // speed
  CoolWarm,  // vorticity, heat rate: diverging, neutral grey at the centre (Moreland 2009)
  Grayscale, // black to white, linear in each channel (ParaView's "Grayscale")
};

// The colour (components 0..1) at t in [0, 1]; t is clamped.
std::array<double, 3> colorAt(ColorMap map, double t);
// Same, as 8-bit RGB, rounded as the lookup tables store it.
std::array<int, 3> colorAt8(ColorMap map, double t);

// Parses "inferno" | "viridis" | "coolwarm" | "grayscale"; throws std::invalid_argument otherwise.
ColorMap colorMapFromName(const std::string& name);
// The map a field is drawn in unless [render].colormap names one.
ColorMap defaultColorMap(const std::string& field);

}  // namespace thermosed
