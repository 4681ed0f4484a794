#pragma once
// Line plots (convergence studies, profiles) as PNG files, drawn with VTK's chart
// module (vtkChartXY) through the same headless OSMesa context as the frames.
#include <filesystem>
#include <string>
#include <vector>

#include "output/plot_spec.hpp"

namespace thermosed {

// Draws `spec` into `png` (written to a temporary name and renamed). Throws
// std::runtime_error when there is no OpenGL context or the file cannot be written.
void writeLinePlot(const PlotSpec& spec, const std::filesystem::path& png);

}  // namespace thermosed
