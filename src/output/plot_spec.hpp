#pragma once
// What a line plot shows (series, axes, size), as plain data: the code that computes a
// study fills it, and the render side draws it (render/line_plot.hpp), so that a study
// does not depend on how or whether pictures are made.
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

}  // namespace thermosed
