#pragma once
// DIR/metrics.csv: one row per step. Each row goes out with a single write() on a file opened for
// appending, so a run killed at any moment leaves only whole rows.
#include <filesystem>
#include <string>

#include "sim/simulation.hpp"

namespace fibresph::io {

class MetricsWriter {
 public:
  explicit MetricsWriter(const std::filesystem::path& path);
  ~MetricsWriter();
  MetricsWriter(const MetricsWriter&) = delete;
  MetricsWriter& operator=(const MetricsWriter&) = delete;

  void write(const StepRecord& record);
  static const char* header();

 private:
  int fd_ = -1;
  std::filesystem::path path_;
};

}  // namespace fibresph::io
