#include "postproc/plots.hpp"

#include <cmath>
#include <stdexcept>

#include <vtkAxis.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

#include "postproc/window_png.hpp"


namespace fibresph::postproc {

void write_plot(const std::filesystem::path& png, const PlotSpec& plot) {
  vtkNew<vtkContextView> view;
  view->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
  view->GetRenderWindow()->SetOffScreenRendering(1);
  view->GetRenderWindow()->SetSize(plot.width, plot.height);
  vtkNew<vtkChartXY> chart;
  view->GetScene()->AddItem(chart);
  chart->SetTitle(plot.title);
  chart->GetTitleProperties()->SetFontSize(18);
  chart->GetAxis(vtkAxis::BOTTOM)->SetTitle(plot.x_title);
  chart->GetAxis(vtkAxis::LEFT)->SetTitle(plot.y_title);
  if (plot.log_x) chart->GetAxis(vtkAxis::BOTTOM)->SetLogScale(true);
  if (plot.log_y) chart->GetAxis(vtkAxis::LEFT)->SetLogScale(true);
  chart->SetShowLegend(plot.curves.size() > 1);
  // Colour-blind-safe line colours (Okabe & Ito); from the seventh curve on they repeat, dashed.
  const unsigned char colours[][3] = {{0, 114, 178}, {213, 94, 0}, {0, 158, 115}, {204, 121, 167}, {230, 159, 0}, {86, 180, 233}};
  constexpr std::size_t colour_count = sizeof(colours) / sizeof(colours[0]);
  std::vector<vtkSmartPointer<vtkTable>> tables;
  for (std::size_t c = 0; c < plot.curves.size(); ++c) {
    const auto& curve = plot.curves[c];
    vtkNew<vtkDoubleArray> x, y;
    x->SetName(plot.x_title.c_str());
    y->SetName(curve.name.c_str());
    for (std::size_t i = 0; i < curve.x.size() && i < curve.y.size(); ++i) {
      if (std::isnan(curve.x[i]) || std::isnan(curve.y[i]) || (plot.log_y && !(curve.y[i] > 0.0)) ||
          (plot.log_x && !(curve.x[i] > 0.0)))
        continue;
      x->InsertNextValue(curve.x[i]);
      y->InsertNextValue(curve.y[i]);
    }
    if (x->GetNumberOfTuples() == 0) continue;
    auto table = vtkSmartPointer<vtkTable>::New();
    table->AddColumn(x);
    table->AddColumn(y);
    tables.push_back(table);
    vtkPlot* line = chart->AddPlot(x->GetNumberOfTuples() > 1 ? vtkChart::LINE : vtkChart::POINTS);
    line->SetInputData(table, 0, 1);
    const auto* rgb = colours[c % colour_count];
    line->SetColor(rgb[0], rgb[1], rgb[2], 255);
    line->SetWidth(2.5);
    if (curve.dashed || (c / colour_count) % 2 == 1) line->GetPen()->SetLineType(vtkPen::DASH_LINE);
  }
  save_window_png(view->GetRenderWindow(), png);
}

}  // namespace fibresph::postproc
