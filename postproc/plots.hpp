#pragma once
// Line plots as PNG with VTK's charts, offscreen (a PrivateXServer must be held): fill fraction,
// kinetic energy and orientation factors against time, fibre density and orientation against
// wall distance. The numbers behind each are the run folder's CSV files.
#include <filesystem>
#include <string>
#include <vector>

namespace fibresph::postproc {

struct Curve {
  std::string name;
  std::vector<double> x, y;  // points with a NaN are left out
  bool dashed = false;        // a guide line rather than data
};

struct PlotSpec {
  std::string title, x_title, y_title;
  std::vector<Curve> curves;
  bool log_x = false, log_y = false;
  int width = 900, height = 540;
};

// Written atomically; throws std::runtime_error when VTK cannot render it.
void write_plot(const std::filesystem::path& png, const PlotSpec& plot);

}  // namespace fibresph::postproc
