#include "bench_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "io/atomic_file.hpp"
#include "postproc/plots.hpp"

namespace fibresph::bench {

namespace {

std::string format(const char* spec, double value) {
  if (std::isnan(value)) return "-";
  char text[64];
  std::snprintf(text, sizeof text, spec, value);
  return text;
}

std::string percent(double value) { return std::isnan(value) ? "-" : format("%.3g %%", 100 * value); }

std::string shell_output(const std::string& command) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) return "";
  std::string out;
  char buffer[256];
  while (std::fgets(buffer, sizeof buffer, pipe.get())) out += buffer;
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  return out;
}

std::string steps_text(const Measurement& m) { return std::to_string(m.steps) + (m.extrapolated ? " *" : ""); }
std::string wall_text(const Measurement& m) { return format("%.4g", m.wall_seconds) + (m.extrapolated ? " *" : ""); }

}  // namespace

void print_header() {
  std::printf("%-15s %-17s %-17s %3s %9s %10s %9s %11s %10s %7s %7s %8s %11s %11s\n", "case", "variant", "level", "thr",
              "particles", "steps", "mean dt", "wall s", "p-steps/s", "PPE it", "visc it", "peak MB", "error",
              "error 2");
  std::fflush(stdout);
}

namespace {
// The note column: the case's note, then the step profile.
std::string note_cell(const Measurement& m) {
  if (m.profile.empty()) return m.note;
  return m.note + (m.note.empty() ? "" : "; ") + "step: " + m.profile;
}
}  // namespace

void print_row(const Measurement& m) {
  std::printf("%-15s %-17s %-17s %3d %9d %10s %9.3g %11s %10.3g %7.1f %7.1f %8.0f %11s %11s%s\n", m.case_name.c_str(),
              m.variant.c_str(), m.level.c_str(), m.threads, m.particles, steps_text(m).c_str(), m.mean_dt,
              wall_text(m).c_str(), m.particle_steps_per_second, m.ppe_iterations_per_step,
              m.viscous_iterations_per_step, m.peak_memory_mb, percent(m.error).c_str(), percent(m.error2).c_str(),
              m.note.empty() ? "" : ("  " + m.note).c_str());
  if (!m.profile.empty()) std::printf("    step profile: %s\n", m.profile.c_str());
  std::fflush(stdout);
}

void write_csv(const std::filesystem::path& path, const std::vector<Measurement>& rows) {
  std::ostringstream out;
  out.precision(10);
  out << "case,dimension,variant,level,reference,particles,steps,simulated_seconds,mean_dt,wall_seconds,"
         "particle_steps_per_second,ppe_iterations_per_step,viscous_iterations_per_step,peak_memory_mb,threads,"
         "error_name,error,error2_name,error2,extrapolated,note,step_profile\n";
  auto quoted = [](const std::string& s) { return "\"" + s + "\""; };
  for (const auto& m : rows)
    out << m.case_name << ',' << m.dimension << ',' << m.variant << ',' << quoted(m.level) << ',' << m.reference << ','
        << m.particles << ',' << m.steps << ',' << m.simulated << ',' << m.mean_dt << ',' << m.wall_seconds << ','
        << m.particle_steps_per_second << ',' << m.ppe_iterations_per_step << ',' << m.viscous_iterations_per_step
        << ',' << m.peak_memory_mb << ',' << m.threads << ',' << quoted(m.error_name) << ',' << m.error << ','
        << quoted(m.error2_name) << ',' << m.error2 << ',' << m.extrapolated << ',' << quoted(m.note) << ',' << quoted(m.profile) << '\n';
  io::write_text_atomically(path, out.str());
}

namespace {

// A case that measures cost only (the scaling sweep) has no error to plot against wall time.
bool cost_only(const std::string& case_name, const std::vector<Measurement>& rows) {
  return std::none_of(rows.begin(), rows.end(),
                      [&](const Measurement& m) { return m.case_name == case_name && m.error > 0.0; });
}

std::string curve_label(const Measurement& m) { return m.variant + " (" + std::to_string(m.threads) + " thr)"; }

// Error against wall time, one curve per variant and thread count (the reference run left out).
postproc::PlotSpec error_plot(const std::string& name, const std::vector<Measurement>& rows) {
  postproc::PlotSpec plot;
  std::string measure;
  std::map<std::string, std::size_t> curve_of;
  for (const auto& m : rows) {
    if (m.case_name != name || m.reference || !(m.error > 0.0)) continue;
    const std::string label = curve_label(m);
    if (!curve_of.count(label)) {
      curve_of[label] = plot.curves.size();
      plot.curves.push_back({label, {}, {}});
      measure = m.error_name;
    }
    auto& curve = plot.curves[curve_of[label]];
    curve.x.push_back(m.wall_seconds);
    curve.y.push_back(m.error);
  }
  plot.title = name + ": error against wall time";
  plot.x_title = "wall time [s]";
  plot.y_title = "error: " + measure;
  plot.log_x = plot.log_y = true;
  return plot;
}

// Wall time per step against particles, one curve per variant and thread count, with N^1 and
// N^1.1 dashed through the cheapest run at the fewest particles: issue 6's target is a slope of at
// most 1.1.
postproc::PlotSpec cost_plot(const std::string& name, const std::vector<Measurement>& rows) {
  postproc::PlotSpec plot;
  std::map<std::string, std::size_t> curve_of;
  double smallest = 0.0, largest = 0.0, cost_at_smallest = 0.0;
  for (const auto& m : rows) {
    if (m.case_name != name || !(m.wall_seconds > 0.0) || m.steps <= 0 || m.particles <= 0) continue;
    const std::string label = curve_label(m);
    if (!curve_of.count(label)) {
      curve_of[label] = plot.curves.size();
      plot.curves.push_back({label, {}, {}});
    }
    const double cost = m.wall_seconds / m.steps;
    plot.curves[curve_of[label]].x.push_back(m.particles);
    plot.curves[curve_of[label]].y.push_back(cost);
    if (smallest == 0.0 || m.particles < smallest || (m.particles == smallest && cost < cost_at_smallest)) {
      smallest = m.particles;
      cost_at_smallest = cost;
    }
    largest = std::max(largest, double(m.particles));
  }
  if (largest > smallest)
    for (const double p : {1.0, 1.1})
      plot.curves.push_back({p == 1.0 ? "N^1" : "N^1.1", {smallest, largest},
                             {cost_at_smallest, cost_at_smallest * std::pow(largest / smallest, p)}, true});
  plot.title = name + ": wall time per step against particles";
  plot.x_title = "particles";
  plot.y_title = "wall time per step [s]";
  plot.log_x = plot.log_y = true;
  return plot;
}

}  // namespace

std::map<std::string, std::filesystem::path> write_plots(const std::filesystem::path& prefix,
                                                         const std::vector<Measurement>& rows) {
  std::map<std::string, std::filesystem::path> files;
  std::vector<std::string> case_names;
  for (const auto& m : rows)
    if (std::find(case_names.begin(), case_names.end(), m.case_name) == case_names.end())
      case_names.push_back(m.case_name);
  for (const auto& name : case_names) {
    const postproc::PlotSpec plot = cost_only(name, rows) ? cost_plot(name, rows) : error_plot(name, rows);
    if (plot.curves.empty()) continue;
    const std::filesystem::path png = prefix.string() + name + ".png";
    postproc::write_plot(png, plot);
    files[name] = png;
  }
  return files;
}

RunContext current_context(int argc, char** argv) {
  RunContext c;
  std::ifstream cpuinfo("/proc/cpuinfo");
  for (std::string line; std::getline(cpuinfo, line);)
    if (line.rfind("model name", 0) == 0) {
      c.machine = line.substr(line.find(':') + 2);
      break;
    }
  c.machine += ", " + std::to_string(std::thread::hardware_concurrency()) + " cores";
  const std::string source = FIBRESPH_SOURCE_DIR;
  c.commit = shell_output("git -C '" + source + "' rev-parse --short HEAD 2>/dev/null");
  if (c.commit.empty()) c.commit = "unknown";
  if (!shell_output("git -C '" + source + "' status --porcelain --untracked-files=no 2>/dev/null").empty())
    c.commit += " + local changes";
  const std::time_t now = std::time(nullptr);
  char date[32];
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  c.date = date;
  for (int i = 0; i < argc; ++i) c.command += (i ? " " : "") + std::string(i ? argv[i] : "fibresph-bench");
  return c;
}

std::string markdown(const Case& c, const std::vector<Measurement>& rows, const RunContext& context,
                     const std::map<std::string, std::filesystem::path>& plots,
                     const std::filesystem::path& markdown_folder) {
  std::ostringstream md;
  std::vector<const Measurement*> mine;
  for (const auto& m : rows)
    if (m.case_name == c.name) mine.push_back(&m);
  if (mine.empty()) return "";
  const Measurement& first = *mine.front();
  md << "### " << c.name << "\n\n" << c.description << "\n\nMeasured by `" << context.command << "` on "
     << context.machine << ", commit " << context.commit << ", " << context.date
     << ". Release build. `*`: steps and wall time extrapolated from a short run (the note says how many steps "
        "were measured). Peak memory: the bench process's resident-set high-water mark at the end of the run; the "
        "runs share the process, so after a larger run it shows what the allocator kept (exact for the largest "
        "run).\n\n";
  md << "| variant | level | threads | particles | steps | mean dt [s] | wall [s] | particle-steps/s | PPE it/step | "
        "viscous it/step | peak memory [MB] | "
     << first.error_name << " | " << (first.error2_name.empty() ? "-" : first.error2_name) << " | note |\n";
  md << "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n";
  for (const Measurement* m : mine)
    md << "| " << m->variant << " | " << m->level << " | " << (m->threads > 0 ? std::to_string(m->threads) : "-")
       << " | " << m->particles << " | "
       << steps_text(*m) << " | " << format("%.3g", m->mean_dt) << " | " << wall_text(*m) << " | "
       << format("%.3g", m->particle_steps_per_second) << " | " << format("%.1f", m->ppe_iterations_per_step) << " | "
       << format("%.1f", m->viscous_iterations_per_step) << " | " << (std::isnan(m->peak_memory_mb) ? "-" : format("%.0f", m->peak_memory_mb))
       << " | " << (m->reference ? "reference" : percent(m->error)) << " | " << (m->reference ? "-" : percent(m->error2))
       << " | " << note_cell(*m) << " |\n";
  // Thread speed-up: the same variant and level at the fewest and the most threads.
  std::map<std::pair<std::string, std::string>, std::map<int, double>> walls;
  for (const Measurement* m : mine)
    if (!m->reference && m->wall_seconds > 0.0) walls[{m->variant, m->level}][m->threads] = m->wall_seconds;  // failed runs have none
  std::ostringstream speedups;
  for (const auto& [key, by_threads] : walls)
    if (by_threads.size() > 1)
      speedups << (speedups.tellp() > 0 ? ", " : "") << key.first << " at " << key.second << ": "
               << format("%.2f", by_threads.begin()->second / by_threads.rbegin()->second) << "x";
  if (speedups.tellp() > 0) md << "\nSpeed-up from the fewest to the most threads: " << speedups.str() << ".\n";
  // Growth of the cost per step with N between successive levels of a variant.
  if (c.name == "scaling") {
    std::map<std::pair<std::string, int>, std::vector<const Measurement*>> series;
    for (const Measurement* m : mine) series[{m->variant, m->threads}].push_back(m);
    auto exponent = [](const Measurement* from, const Measurement* to) {
      const double cost0 = from->wall_seconds / from->steps, cost1 = to->wall_seconds / to->steps;
      return std::log(cost1 / cost0) / std::log(double(to->particles) / from->particles);
    };
    md << "\nExponent p of cost per step ~ N^p between successive levels:";
    for (const auto& [key, list] : series) {
      md << " " << key.first << " (" << key.second << " thr):";
      for (std::size_t i = 1; i < list.size(); ++i) md << " " << format("%.2f", exponent(list[i - 1], list[i]));
      if (list.size() > 2)
        md << " (first to last level: " << format("%.3f", exponent(list.front(), list.back())) << ")";
      md << ";";
    }
    md << "\n";
  }
  if (const auto png = plots.find(c.name); png != plots.end()) {
    const char* caption = cost_only(c.name, rows) ? "wall time per step against particles" : "error against wall time";
    md << "\n![" << c.name << ": " << caption << "]("
       << std::filesystem::relative(std::filesystem::absolute(png->second), markdown_folder).string() << ")\n";
  }
  return md.str();
}

void splice_markdown(const std::filesystem::path& file, const std::string& case_name, const std::string& generated) {
  const std::string begin = "<!-- fibresph-bench: " + case_name + " begin -->",
                    end = "<!-- fibresph-bench: " + case_name + " end -->";
  std::string text;
  if (std::ifstream in{file}) {
    std::ostringstream all;
    all << in.rdbuf();
    text = all.str();
  }
  const std::string block = begin + "\n" + generated + end;
  const auto b = text.find(begin), e = text.find(end);
  if (b != std::string::npos && e != std::string::npos && e > b)
    text.replace(b, e + end.size() - b, block);
  else
    text += (text.empty() || text.back() == '\n' ? "\n" : "\n\n") + block + "\n";
  io::write_text_atomically(file, text);
}

}  // namespace fibresph::bench
