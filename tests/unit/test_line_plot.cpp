// Plots drawn headless through OSMesa with vtkChartXY: a rising red line must come out
// as red pixels whose image rows fall as their columns grow (y up is row down).
#include <gtest/gtest.h>

#ifdef THERMOSED_WITH_RENDER

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>

#include <cstdlib>
#include <filesystem>

#include "render/line_plot.hpp"

using namespace thermosed;

TEST(LinePlot, DrawsARisingLineWhereItShould) {
  PlotSpec spec;
  spec.title = "test";
  spec.x_label = "x";
  spec.y_label = "y";
  PlotSeries s;
  s.label = "y = x";
  s.rgb[0] = 255;
  s.rgb[1] = 0;
  s.rgb[2] = 0;
  for (int i = 0; i <= 10; ++i) {
    s.x.push_back(i);
    s.y.push_back(i);
  }
  spec.series.push_back(s);
  const auto path = std::filesystem::temp_directory_path() / "thermosed_line_plot_test.png";
  writeLinePlot(spec, path);
  ASSERT_TRUE(std::filesystem::exists(path));

  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* img = reader->GetOutput();
  int dims[3];
  img->GetDimensions(dims);
  ASSERT_EQ(dims[0], spec.width);
  ASSERT_EQ(dims[1], spec.height);
  // VTK image rows count upwards: a rising line has its red pixels' row grow with column.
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
  ASSERT_GT(n, 200) << "too few red pixels";
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  EXPECT_GT(slope, 0.3);  // the plot area is wider than tall, so the slope is below 1
  if (!std::getenv("THERMOSED_KEEP_TEST_OUTPUT")) std::filesystem::remove(path);
}

#endif  // THERMOSED_WITH_RENDER
