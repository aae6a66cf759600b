#include "io/metrics.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "io/atomic_file.hpp"
#include "sim/yield_formulation.hpp"

namespace fibresph::io {

namespace {

// metrics.csv's columns: the name, how it is printed and where it comes from, in one place. The
// fibre columns are there only for a run with fibres, the inclusion column only for one with
// inclusions, and both come after the extra columns (the order of the files written before they
// moved here, which a resumed run appends to).
enum class Part { every_run, fibres, inclusions, exact_yield };

struct Column {
  const char* name;
  const char* format;
  double (*value)(const StepRecord&);
  Part part = Part::every_run;
};

bool wanted(Part part, MetricsParts parts) {
  return part == Part::every_run || (part == Part::fibres && parts.fibres) || (part == Part::inclusions && parts.inclusions) ||
         (part == Part::exact_yield && parts.exact_yield);
}

const Column column_table[] = {
    {"time", "%.10g", [](const StepRecord& r) { return r.time; }},
    {"step", "%.0f", [](const StepRecord& r) { return static_cast<double>(r.step); }},
    {"dt", "%.6g", [](const StepRecord& r) { return r.dt; }},
    {"kinetic_energy", "%.8g", [](const StepRecord& r) { return r.kinetic_energy; }},
    {"max_speed", "%.8g", [](const StepRecord& r) { return r.max_speed; }},
    {"ppe_iterations", "%.0f", [](const StepRecord& r) { return static_cast<double>(r.ppe_iterations); }},
    {"ppe_residual", "%.3e", [](const StepRecord& r) { return r.ppe_residual; }},
    {"viscous_iterations", "%.0f", [](const StepRecord& r) { return static_cast<double>(r.viscous_iterations); }},
    {"free_surface_particles", "%.0f", [](const StepRecord& r) { return static_cast<double>(r.free_surface_count); }},
    {"wall_seconds", "%.3f", [](const StepRecord& r) { return r.wall_seconds; }},
    {"rms_speed", "%.8g", [](const StepRecord& r) { return r.rms_speed; }},
    {"volume_drift", "%.4e", [](const StepRecord& r) { return r.volume_drift; }},
    {"spilled_fraction", "%.4e", [](const StepRecord& r) { return r.spilled_fraction; }},
    {"fibre_length_error", "%.8g", [](const StepRecord& r) { return r.fibre_length_error; }, Part::fibres},
    {"fibre_extra_solves", "%.8g", [](const StepRecord& r) { return static_cast<double>(r.fibre_solves); }, Part::fibres},
    {"fibre_wall_contacts", "%.8g", [](const StepRecord& r) { return static_cast<double>(r.fibre_wall_contacts); }, Part::fibres},
    {"inclusion_speed", "%.6e", [](const StepRecord& r) { return r.inclusion_speed; }, Part::inclusions},
    {"yield_iterations", "%.0f", [](const StepRecord& r) { return static_cast<double>(r.yield_iterations); }, Part::exact_yield},
    {"yield_residual", "%.3e", [](const StepRecord& r) { return r.yield_residual; }, Part::exact_yield},
};

}  // namespace

template <int D>
MetricsParts metrics_parts(const SimulationSettings<D>& settings, const ParticleSet<D>& particles) {
  const YieldFormulationEntry* yield = find_yield_formulation(settings.yield_formulation);
  return {!particles.fibres.empty(), !particles.inclusions.empty(), yield && yield->exact};
}

template MetricsParts metrics_parts<2>(const SimulationSettings<2>&, const ParticleSet<2>&);
template MetricsParts metrics_parts<3>(const SimulationSettings<3>&, const ParticleSet<3>&);

std::vector<std::string> MetricsWriter::columns(MetricsParts parts, const std::vector<std::string>& extra) {
  std::vector<std::string> names;
  for (const auto& c : column_table)
    if (c.part == Part::every_run) names.push_back(c.name);
  names.insert(names.end(), extra.begin(), extra.end());
  for (const auto& c : column_table)
    if (c.part != Part::every_run && wanted(c.part, parts)) names.push_back(c.name);
  return names;
}

MetricsWriter::MetricsWriter(const std::filesystem::path& path, MetricsParts parts, std::vector<std::string> extra_columns,
                             bool append)
    : path_(path), parts_(parts), extra_(extra_columns.size()) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | (append ? 0 : O_TRUNC), 0644);
  if (fd_ < 0) throw std::runtime_error("cannot open '" + path.string() + "': " + std::strerror(errno));
  if (append) return;
  std::string h;
  for (const auto& name : columns(parts, extra_columns)) h += (h.empty() ? "" : ",") + name;
  h += "\n";
  if (::write(fd_, h.data(), h.size()) != static_cast<ssize_t>(h.size()))
    throw std::runtime_error("cannot write '" + path.string() + "'");
}

MetricsWriter::~MetricsWriter() {
  if (fd_ >= 0) ::close(fd_);
}

void MetricsWriter::write(const StepRecord& r, const std::vector<double>& extra) {
  if (extra.size() != extra_) throw std::logic_error("metrics row has the wrong number of extra values");
  std::string line;
  const auto print = [&](const char* format, double value) {
    char text[64];  // a %g number takes at most 17 characters, a %.0f count fewer (longer ones are cut)
    std::snprintf(text, sizeof text, format, value);
    if (!line.empty()) line += ',';
    line += text;
  };
  for (const auto& c : column_table)
    if (c.part == Part::every_run) print(c.format, c.value(r));
  for (double value : extra) print("%.8g", value);
  for (const auto& c : column_table)
    if (c.part != Part::every_run && wanted(c.part, parts_)) print(c.format, c.value(r));
  line += '\n';
  if (::write(fd_, line.data(), line.size()) != static_cast<ssize_t>(line.size()))
    throw std::runtime_error("cannot write '" + path_.string() + "'");
}

void truncate_metrics(const std::filesystem::path& path, long step) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read '" + path.string() + "'");
  std::string kept, line;
  bool header = true;
  while (std::getline(in, line)) {
    // A row a kill cut short has no newline: it goes, and so do the rows after `step`. Rows go by
    // their step (the second column), not their time: a time is written to 10 digits, and a
    // checkpoint's between frames is no round number, so its own row could read as later.
    const bool complete = !in.eof();
    if (!header) {
      const auto comma = line.find(',');
      char* end = nullptr;
      const char* first = comma == std::string::npos ? line.c_str() + line.size() : line.c_str() + comma + 1;
      const long s = std::strtol(first, &end, 10);
      if (!complete || end == first || s > step) continue;
    }
    header = false;
    kept += line + "\n";
  }
  write_text_atomically(path, kept);
}

}  // namespace fibresph::io
