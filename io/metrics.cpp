#include "io/metrics.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "io/atomic_file.hpp"

namespace fibresph::io {

const char* MetricsWriter::header() {
  return "time,step,dt,kinetic_energy,max_speed,ppe_iterations,ppe_residual,viscous_iterations,"
         "free_surface_particles,wall_seconds,rms_speed,volume_drift,spilled_fraction\n";
}

MetricsWriter::MetricsWriter(const std::filesystem::path& path, std::vector<std::string> extra_columns, bool append)
    : path_(path), extra_(extra_columns.size()) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | (append ? 0 : O_TRUNC), 0644);
  if (fd_ < 0) throw std::runtime_error("cannot open '" + path.string() + "': " + std::strerror(errno));
  if (append) return;
  std::string h = header();
  if (!extra_columns.empty()) {
    h.pop_back();
    for (const auto& c : extra_columns) h += "," + c;
    h += "\n";
  }
  if (::write(fd_, h.data(), h.size()) != static_cast<ssize_t>(h.size()))
    throw std::runtime_error("cannot write '" + path.string() + "'");
}

MetricsWriter::~MetricsWriter() {
  if (fd_ >= 0) ::close(fd_);
}

void MetricsWriter::write(const StepRecord& r, const std::vector<double>& extra) {
  if (extra.size() != extra_) throw std::logic_error("metrics row has the wrong number of extra values");
  char line[1024];
  int length = std::snprintf(line, sizeof line, "%.10g,%ld,%.6g,%.8g,%.8g,%d,%.3e,%d,%d,%.3f,%.8g,%.4e,%.4e", r.time, r.step,
                             r.dt, r.kinetic_energy, r.max_speed, r.ppe_iterations, r.ppe_residual,
                             r.viscous_iterations, r.free_surface_count, r.wall_seconds, r.rms_speed, r.volume_drift,
                             r.spilled_fraction);
  for (double value : extra)
    length += std::snprintf(line + length, sizeof line - length, ",%.8g", value);
  length += std::snprintf(line + length, sizeof line - length, "\n");
  if (::write(fd_, line, length) != length) throw std::runtime_error("cannot write '" + path_.string() + "'");
}

void truncate_metrics(const std::filesystem::path& path, double time) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read '" + path.string() + "'");
  std::string kept, line;
  bool header = true;
  while (std::getline(in, line)) {
    // A row a kill cut short has no newline: it goes, and so do the rows after `time`.
    const bool complete = !in.eof();
    if (!header) {
      char* end = nullptr;
      const double t = std::strtod(line.c_str(), &end);
      if (!complete || end == line.c_str() || t > time * (1.0 + 1e-12)) continue;
    }
    header = false;
    kept += line + "\n";
  }
  write_text_atomically(path, kept);
}

}  // namespace fibresph::io
