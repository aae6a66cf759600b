#include "app/progress.hpp"

#include <unistd.h>

namespace fibresph::app {

namespace {
std::string duration(double seconds) {
  char text[32];
  if (seconds < 0 || seconds > 1e7) return "?";
  if (seconds < 90)
    std::snprintf(text, sizeof text, "%.0f s", seconds);
  else if (seconds < 5400)
    std::snprintf(text, sizeof text, "%.1f min", seconds / 60);
  else
    std::snprintf(text, sizeof text, "%.1f h", seconds / 3600);
  return text;
}
}  // namespace

Progress::Progress(double end_time, int particles, bool quiet)
    : end_time_(end_time), particles_(particles), quiet_(quiet), terminal_(::isatty(STDERR_FILENO) == 1),
      last_(std::chrono::steady_clock::now()) {}

void Progress::update(double time, long step, double dt, double wall_seconds) {
  if (quiet_) return;
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_).count();
  if (since < (terminal_ ? 0.2 : 5.0) && time < end_time_) return;
  last_ = now;
  const double eta = time > 0 ? wall_seconds * (end_time_ - time) / time : -1;
  char line[256];
  std::snprintf(line, sizeof line, "t = %.4g / %.4g s  step %ld  dt %.3g s  %d particles  ETA %s", time, end_time_,
                step, dt, particles_, duration(eta).c_str());
  if (terminal_) {
    std::fprintf(stderr, "\r%-100s", line);
    line_open_ = true;
  } else {
    std::fprintf(stderr, "%s\n", line);
  }
  std::fflush(stderr);
}

void Progress::finish() {
  if (line_open_) std::fprintf(stderr, "\n");
  line_open_ = false;
}

void Progress::message(const std::string& text) {
  if (quiet_) return;
  finish();
  std::fprintf(stderr, "%s\n", text.c_str());
}

}  // namespace fibresph::app
