#include "io/metrics.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace fibresph::io {

const char* MetricsWriter::header() {
  return "time,step,dt,kinetic_energy,max_speed,ppe_iterations,ppe_residual,viscous_iterations,"
         "free_surface_particles,wall_seconds\n";
}

MetricsWriter::MetricsWriter(const std::filesystem::path& path) : path_(path) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_APPEND, 0644);
  if (fd_ < 0) throw std::runtime_error("cannot open '" + path.string() + "': " + std::strerror(errno));
  const std::string h = header();
  if (::write(fd_, h.data(), h.size()) != static_cast<ssize_t>(h.size()))
    throw std::runtime_error("cannot write '" + path.string() + "'");
}

MetricsWriter::~MetricsWriter() {
  if (fd_ >= 0) ::close(fd_);
}

void MetricsWriter::write(const StepRecord& r) {
  char line[512];
  const int length = std::snprintf(line, sizeof line, "%.10g,%ld,%.6g,%.8g,%.8g,%d,%.3e,%d,%d,%.3f\n", r.time, r.step,
                                   r.dt, r.kinetic_energy, r.max_speed, r.ppe_iterations, r.ppe_residual,
                                   r.viscous_iterations, r.free_surface_count, r.wall_seconds);
  if (::write(fd_, line, length) != length) throw std::runtime_error("cannot write '" + path_.string() + "'");
}

}  // namespace fibresph::io
