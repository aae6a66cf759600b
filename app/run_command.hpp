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
  double checkpoint_every = 0.0;  // wall seconds between checkpoints besides those at frames; 0: frames only
};

// Exit status: 0 success, 2 bad input (nothing written), 3 the run went unstable (last good frame
// written), 130 stopped by SIGINT or SIGTERM (frame and checkpoint written; resume continues).
struct ResumeOptions {
  std::string dir;
  int threads = 0;
  bool quiet = false;
  double checkpoint_every = 0.0;
};
int resume_command(const ResumeOptions& options);

// Exit status: 0 success, 2 bad input (nothing written), 3 the run went unstable (last good frame written).
int run_command(const RunOptions& options);

}  // namespace fibresph::app
