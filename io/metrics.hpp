#pragma once
// DIR/metrics.csv: one row per step. Each row goes out with a single write() on a file opened for
// appending, so a run killed at any moment leaves only whole rows.
#include <filesystem>
#include <string>
#include <vector>

#include "sim/simulation.hpp"

namespace fibresph::io {

// The columns a scene's parts add to metrics.csv.
struct MetricsParts {
  bool fibres = false;      // the fibres' constraint error, extra solves and wall contacts
  bool inclusions = false;  // the rigid inclusions' largest speed
  bool exact_yield = false; // an exact-yield formulation's iterations and residual (viscosity.yield)
};

// The parts a run's particles and settings have (a resumed run's come from its checkpoint).
template <int D>
MetricsParts metrics_parts(const SimulationSettings<D>& settings, const ParticleSet<D>& particles);

class MetricsWriter {
 public:
  // The simulation's columns, then extra_columns (a casting's fill: write() takes one value for
  // each), then the fibres' columns, the inclusions' column and the exact yield's (those of `parts`).
  // `append`: go on after the rows already there (a resumed run) instead of starting afresh.
  explicit MetricsWriter(const std::filesystem::path& path, MetricsParts parts = {},
                         std::vector<std::string> extra_columns = {}, bool append = false);
  ~MetricsWriter();
  MetricsWriter(const MetricsWriter&) = delete;
  MetricsWriter& operator=(const MetricsWriter&) = delete;

  void write(const StepRecord& record, const std::vector<double>& extra = {});
  // The header's column names, in order.
  static std::vector<std::string> columns(MetricsParts parts, const std::vector<std::string>& extra = {});

 private:
  int fd_ = -1;
  std::filesystem::path path_;
  MetricsParts parts_;
  std::size_t extra_ = 0;
};

// Keeps the header and the rows up to `step` (a resumed run takes over from there), atomically.
void truncate_metrics(const std::filesystem::path& path, long step);

}  // namespace fibresph::io
