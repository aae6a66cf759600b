#pragma once
// `fibresph postprocess DIR`: the run folder's orientation field and statistics (postproc/).
#include <string>

namespace fibresph::app {

struct PostprocessOptions {
  std::string dir;
  double cell_size = 0.0;     // 0: the scene's postprocess.cell_size
  double distance_bin = 0.0;  // 0: the scene's postprocess.distance_bin
  bool quiet = false;
};

// Exit status: 0 success, 2 not a run folder or unreadable files.
int postprocess_command(const PostprocessOptions& options);

}  // namespace fibresph::app
