// Plots drawn headless through OSMesa with vtkChartXY: a rising red line must come out
// as red pixels whose image rows fall as their columns grow (y up is row down).
#include <gtest/gtest.h>
#include <unistd.h>

#ifdef THERMOSED_WITH_RENDER

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>

#include <cstdlib>
#include <filesystem>
#include <vector>

#include "render/line_plot.hpp"

using namespace thermosed;

namespace {

// Draws one red series into a PNG and returns the least-squares slope (image row against
// column, rows counting upwards) of its red pixels; fails when there are too few of them.
double redLineSlope(bool log_axes, const std::vector<double>& x, const std::vector<double>& y) {
  PlotSpec spec;
  spec.title = "test";
  spec.x_label = "x";
  spec.y_label = "y";
  spec.log_x = spec.log_y = log_axes;
  PlotSeries s;
  s.label = "line";
  s.rgb[0] = 255;
  s.rgb[1] = 0;
  s.rgb[2] = 0;
  s.x = x;
  s.y = y;
  spec.series.push_back(s);
  const auto path = std::filesystem::temp_directory_path() / ("thermosed_line_plot_test_" + std::to_string(::getpid()) + (log_axes ? "_log" : "") + ".png");
  writeLinePlot(spec, path);
  EXPECT_TRUE(std::filesystem::exists(path));

  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* img = reader->GetOutput();
  int dims[3];
  img->GetDimensions(dims);
  EXPECT_EQ(dims[0], spec.width);
  EXPECT_EQ(dims[1], spec.height);
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  long n = 0;
  for (int j = 0; j < dims[1]; ++j)
    for (int i = 0; i < dims[0]; ++i) {
      auto* p = static_cast<unsigned char*>(img->GetScalarPointer(i, j, 0));
      if (p[0] > 200 && p[1] < 80 && p[2] < 80) {
        sx += i;
        sy += j;
        sxx += double(i) * i;
        sxy += double(i) * j;
        ++n;
      }
    }
  if (!std::getenv("THERMOSED_KEEP_TEST_OUTPUT")) std::filesystem::remove(path);
  EXPECT_GT(n, 200) << "too few red pixels";
  if (n < 2) return 0.0;
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

}  // namespace

TEST(LinePlot, DrawsARisingLineWhereItShould) {
  std::vector<double> x, y;
  for (int i = 0; i <= 10; ++i) {
    x.push_back(i);
    y.push_back(i);
  }
  // VTK image rows count upwards: a rising line has its red pixels' row grow with column.
  EXPECT_GT(redLineSlope(false, x, y), 0.3);  // the plot area is wider than tall, so the slope is below 1
}

// Log-log axes (the convergence plot): y = 1/x must come out as a falling line inside the
// chart. Before the second render in writeLinePlot the points were cached in linear
// coordinates and drawn off-chart, leaving only axes.
TEST(LinePlot, DrawsALogLogLine) {
  const std::vector<double> x{10.0, 20.0, 40.0}, y{0.1, 0.05, 0.025};
  EXPECT_LT(redLineSlope(true, x, y), -0.2);
}

#endif  // THERMOSED_WITH_RENDER
