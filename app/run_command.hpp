#pragma once
#include <string>
#include <vector>

namespace fibresph::app {

struct RunOptions {
  std::string scene;
  std::string out;  // empty: runs/<scene name>
  std::vector<std::string> overrides;
  int threads = 0;  // 0: OpenMP's default
  bool quiet = false;
  bool overwrite = false;
};

// Exit status: 0 success, 2 bad input (nothing written), 3 the run went unstable (last good frame written).
int run_command(const RunOptions& options);

}  // namespace fibresph::app
