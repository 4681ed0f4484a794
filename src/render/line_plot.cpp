#include "render/line_plot.hpp"

#include <vtkAutoInit.h>
#include <vtkAxis.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkPlotPoints.h>
#include <vtkRenderer.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

#include <fstream>
#include <stdexcept>

#include "util/atomic_file.hpp"
#include "render/frame_writer.hpp"
#include "render/offscreen_context.hpp"

// The 2D context device lives in RenderingContextOpenGL2 and is found through the
// object factory, which needs its module initialised (as offscreen_context.cpp does for
// the 3D side).
VTK_MODULE_INIT(vtkRenderingContextOpenGL2);

namespace thermosed {

void writeLinePlot(const PlotSpec& spec, const std::filesystem::path& png) {
  OffscreenContext ctx(spec.width, spec.height);
  ctx.makeCurrent();
  vtkNew<vtkContextView> view;
  view->SetRenderWindow(ctx.window());
  view->GetRenderer()->SetBackground(1.0, 1.0, 1.0);

  vtkNew<vtkChartXY> chart;
  view->GetScene()->AddItem(chart);
  chart->SetTitle(spec.title);
  chart->GetTitleProperties()->SetFontSize(18);
  chart->SetShowLegend(spec.series.size() > 1);
  chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::RIGHT);
  chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
  vtkAxis* xa = chart->GetAxis(vtkAxis::BOTTOM);
  vtkAxis* ya = chart->GetAxis(vtkAxis::LEFT);
  xa->SetTitle(spec.x_label);
  ya->SetTitle(spec.y_label);
  xa->SetLogScale(spec.log_x);
  ya->SetLogScale(spec.log_y);
  for (vtkAxis* a : {xa, ya}) {
    a->GetTitleProperties()->SetFontSize(15);
    a->GetLabelProperties()->SetFontSize(13);
  }

  // Each series keeps its own table alive through the plot's input.
  for (const PlotSeries& s : spec.series) {
    if (s.x.size() != s.y.size() || s.x.empty()) throw std::invalid_argument("plot series '" + s.label + "' is empty or ragged");
    vtkNew<vtkTable> table;
    vtkNew<vtkDoubleArray> xs, ys;
    xs->SetName("x");
    ys->SetName(s.label.c_str());
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      xs->InsertNextValue(s.x[i]);
      ys->InsertNextValue(s.y[i]);
    }
    table->AddColumn(xs);
    table->AddColumn(ys);
    vtkPlot* plot = chart->AddPlot(s.line ? vtkChart::LINE : vtkChart::POINTS);
    plot->SetInputData(table, 0, 1);
    plot->SetColor(s.rgb[0], s.rgb[1], s.rgb[2], 255);
    plot->SetWidth(2.5f);
    plot->SetLabel(s.label);
    if (auto* pts = vtkPlotPoints::SafeDownCast(plot); pts && s.markers) {
      pts->SetMarkerStyle(vtkPlotPoints::CIRCLE);
      pts->SetMarkerSize(8.0f);
    }
  }

  ctx.render();
  if (spec.log_x || spec.log_y) {
    // A log axis becomes active only once the first render has found positive bounds, while
    // the plots have already cached their points in linear coordinates (then drawn off-chart):
    // invalidate the caches and draw again.
    for (vtkIdType i = 0; i < chart->GetNumberOfPlots(); ++i) chart->GetPlot(i)->GetInput()->Modified();
    chart->RecalculateBounds();
    ctx.render();
  }
  std::vector<std::uint8_t> rgb;
  ctx.copyRgb(rgb);
  const std::string bytes = encodePng(rgb.data(), spec.width, spec.height);
  writeFileAtomically(png, bytes);
}

}  // namespace thermosed
