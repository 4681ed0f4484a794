#pragma once
// Line plots (convergence studies, profiles) as PNG files, drawn with VTK's chart
// module (vtkChartXY) through the same headless OSMesa context as the frames.
#include <filesystem>
#include <string>
#include <vector>

namespace thermosed {

struct PlotSeries {
  std::string label;
  std::vector<double> x, y;
  unsigned char rgb[3] = {31, 119, 180};
  bool line = true;    // false: markers only
  bool markers = true;
};

struct PlotSpec {
  std::string title, x_label, y_label;
  bool log_x = false, log_y = false;
  int width = 900, height = 640;
  std::vector<PlotSeries> series;
};

// Draws `spec` into `png` (written to a temporary name and renamed). Throws
// std::runtime_error when there is no OpenGL context or the file cannot be written.
void writeLinePlot(const PlotSpec& spec, const std::filesystem::path& png);

}  // namespace thermosed
