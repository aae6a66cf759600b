#pragma once
// A live progress line on a terminal (rewritten in place), plain log lines every few seconds
// otherwise, nothing with --quiet.
#include <chrono>
#include <cstdio>
#include <string>

namespace fibresph::app {

class Progress {
 public:
  Progress(double end_time, int particles, bool quiet);
  void update(double time, long step, double dt, double wall_seconds);
  void finish();  // ends the terminal line
  void message(const std::string& text);  // a line that does not clash with the progress line

 private:
  double end_time_;
  int particles_;
  bool quiet_, terminal_;
  bool line_open_ = false;
  std::chrono::steady_clock::time_point last_;
};

}  // namespace fibresph::app
