#include "casting_history.hpp"

#include <algorithm>
#include <chrono>
#include <thread>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "io/checkpoint.hpp"
#include "io/run_folder.hpp"
#include "saved_reference.hpp"

namespace fibresph::bench {

namespace fs = std::filesystem;

double mould_orientation_x(const ParticleSet<2>& q, const Domain<2>& domain) {
  double sum = 0.0;
  int count = 0;
  for (const auto& f : q.fibres) {
    const Vec<2> a = q.position.col(f.first);
    const Vec<2> d = domain.displacement(q.position.col(f.second), a);
    const Vec<2> centre = a + 0.5 * d;
    if (centre.x() < 0.0 || centre.x() > 0.2 || centre.y() < 0.0 || centre.y() > 0.2) continue;
    sum += std::abs(d.x()) / d.norm();
    ++count;
  }
  return count > 0 ? sum / count : std::nan("");
}

namespace {

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

}  // namespace

CastingHistory read_casting_run(const fs::path& dir, const io::Scene& expected, Measurement& row) {
  const fs::path scene_file = dir / "scene.json";
  if (!fs::is_regular_file(scene_file))
    throw std::runtime_error("reference run '" + dir.string() + "' is not a run folder (it has no scene.json)");
  const io::Scene scene = io::load_scene(scene_file.string());
  if (scene.name != expected.name)
    throw std::runtime_error("reference run '" + scene_file.string() + "': scene '" + scene.name + "', not '" +
                             expected.name + "'");
  check_reference_scene(scene_file.string(), scene.resolved, expected.resolved);
  const auto setup = io::make_setup<2>(scene);

  const fs::path metrics_file = dir / "metrics.csv";
  const io::CsvTable metrics = io::read_csv(metrics_file);
  const auto time = metrics.values("time");
  const auto fill = metrics.values("mould_fill_fraction");
  if (time.empty()) throw std::runtime_error("reference run '" + metrics_file.string() + "' has no steps");
  const auto checkpoint = io::CheckpointStore(dir).newest_valid<2>();
  const auto& state = checkpoint.state;
  const bool at_end = state.time >= setup.settings.end_time * (1.0 - 1e-12);
  const bool at_rest = setup.settings.rest_speed > 0.0 && state.resting_since >= 0.0 &&
                       state.time - state.resting_since >= setup.settings.rest_duration * (1.0 - 1e-9);
  if (!(at_end || at_rest) || std::abs(state.time - time.back()) > 1e-9 * std::max(1.0, state.time))
    throw std::runtime_error("reference run '" + dir.string() + "' has not finished: its newest checkpoint is at t = " +
                             number(state.time) + " s, its metrics.csv ends at t = " + number(time.back()) +
                             " s, and the mix is not at rest (still running, or stopped: continue it with "
                             "fibresph resume " + dir.string() + ")");

  // The fill fraction after every step; metrics.csv starts after the first step, whose fill is
  // taken for t = 0 (the bench samples the initial state there).
  CastingHistory history;
  history.time.push_back(0.0);
  history.fill.push_back(fill.front());
  history.time.insert(history.time.end(), time.begin(), time.end());
  history.fill.insert(history.fill.end(), fill.begin(), fill.end());
  history.orientation_x = mould_orientation_x(checkpoint.particles, setup.settings.domain);

  const auto ppe = metrics.values("ppe_iterations");
  const auto viscous = metrics.values("viscous_iterations");
  const long steps = static_cast<long>(metrics.values("step").back());
  row.particles = checkpoint.particles.fluid_count;
  row.steps = steps;
  row.simulated = state.time;
  row.mean_dt = state.time / std::max<long>(steps, 1);
  row.wall_seconds = metrics.values("wall_seconds").back();
  row.particle_steps_per_second = row.wall_seconds > 0 ? row.particles * static_cast<double>(steps) / row.wall_seconds : 0.0;
  for (double v : ppe) row.ppe_iterations_per_step += v / ppe.size();
  for (double v : viscous) row.viscous_iterations_per_step += v / viscous.size();
  row.peak_memory_mb = std::nan("");
  row.threads = 0;
  row.note = "read from the run folder " + dir.string() + " (fibresph run" +
             (scene.resolved["pressure"]["solver"] == expected.resolved["pressure"]["solver"]
                  ? std::string()
                  : ", pressure.solver=" + scene.resolved["pressure"]["solver"].get<std::string>()) +
             (scene.resolved["viscosity"]["solver"] == expected.resolved["viscosity"]["solver"]
                  ? std::string()
                  : ", viscosity.solver=" + scene.resolved["viscosity"]["solver"].get<std::string>()) +
             "; wall time as the run recorded it, output included; threads not recorded)";
  return history;
}

void wait_for_casting_run(const fs::path& dir, const io::Scene& expected,
                          const std::function<void(const std::string&)>& say) {
  using namespace std::chrono_literals;
  const auto stalled_after = 10min;
  auto last_said = std::chrono::steady_clock::now() - 1h;
  for (;;) {
    std::string why;
    try {
      Measurement unused;
      read_casting_run(dir, expected, unused);
      return;
    } catch (const std::exception& e) {
      why = e.what();  // not finished yet, or caught between two writes of the run
    }
    const fs::path metrics = dir / "metrics.csv";
    std::error_code error;
    const auto written = fs::last_write_time(metrics, error);
    if (error || fs::file_time_type::clock::now() - written > stalled_after)
      throw std::runtime_error("reference run '" + dir.string() + "' has made no progress for 10 minutes (" +
                               metrics.string() + " unchanged); " + why);
    if (std::chrono::steady_clock::now() - last_said >= stalled_after) {
      say("waiting for the reference run: " + why);
      last_said = std::chrono::steady_clock::now();
    }
    std::this_thread::sleep_for(5s);
  }
}

}  // namespace fibresph::bench
