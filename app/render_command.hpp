#pragma once
// `fibresph render DIR` and `fibresph report DIR`: pictures, plots and the HTML page of a run.
#include <string>

namespace fibresph::app {

struct RenderCommandOptions {
  std::string dir;
  double time = -1.0;  // < 0: the last frame
  bool all = false;
  std::string color_by = "velocity";
  std::string size = "1280x720";
  std::string out;     // PNG (one frame) or folder (--all); default DIR/images/
  bool orientation = false;
  bool quiet = false;
};

// Exit status: 0 success, 2 bad arguments or not a run folder, 4 no display could be had.
int render_command(const RenderCommandOptions& options);

struct ReportOptions {
  std::string dir;
  bool quiet = false;
};

int report_command(const ReportOptions& options);

}  // namespace fibresph::app
