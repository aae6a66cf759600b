#include "app/run_command.hpp"

#include <omp.h>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "app/progress.hpp"
#include "io/atomic_file.hpp"
#include "io/case.hpp"
#include "io/checkpoint.hpp"
#include "io/metrics.hpp"
#include "io/scene.hpp"
#include "io/vtk_writers.hpp"
#include "postproc/run_description.hpp"
#include "postproc/run_postprocess.hpp"
#include "postproc/scene_metrics.hpp"
#include "sim/simulation.hpp"

namespace fibresph::app {

namespace fs = std::filesystem;

namespace {

// SIGINT / SIGTERM: finish the step, write the frame and a checkpoint, exit 130.
volatile std::sig_atomic_t stop_signal = 0;
extern "C" void request_stop(int signal) { stop_signal = signal; }

void install_stop_handlers() {
  stop_signal = 0;
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  // A file over the size limit (ulimit -f, quotas) must fail its write with EFBIG, which ends the
  // run with exit 4 and whole files, instead of killing the process.
  std::signal(SIGXFSZ, SIG_IGN);
}

// Writes frames, metrics and checkpoints of a running simulation into the run folder.
template <int D>
class RunFolderWriter final : public SimulationObserver<D> {
 public:
  // `resume_time` >= 0: a resumed run, whose series and metrics go on after that time. `parts`:
  // metrics.csv's optional columns (fibres, inclusions, an exact yield's iterations);
  // `scene_metrics`: the scene's own (a casting's fill), computed from the particles after every step.
  RunFolderWriter(const fs::path& dir, const Domain<D>& domain, const postproc::RunDescription& run, Progress& progress,
                  double checkpoint_every, double resume_time, io::MetricsParts parts, postproc::SceneMetrics<D> scene_metrics)
      : series_(dir, "particles"),
        metrics_(dir / "metrics.csv", parts, scene_metrics.names(), resume_time >= 0.0),
        scene_metrics_(std::move(scene_metrics)), progress_(progress), dir_(dir), domain_(domain), run_(run), checkpoints_(dir),
        checkpoint_every_(checkpoint_every) {
    if (resume_time < 0.0) return;
    series_.resume(resume_time);
    if (fs::exists(dir_ / "fibres.pvd")) {
      fibre_series_ = std::make_unique<io::FibreSeries>(dir_, "fibres");
      fibre_series_->resume(resume_time);
      orientation_series_ = std::make_unique<io::ImageSeries>(dir_, "orientation");
      orientation_series_->resume(resume_time);
    }
  }
  void on_step(const ParticleSet<D>& particles, const StepRecord& r) override {
    metrics_.write(r, scene_metrics_.values(particles));
    progress_.update(r.time, r.step, r.dt, r.wall_seconds);
  }
  void on_frame(const ParticleSet<D>& particles, const StepRecord& r, bool) override {
    const auto frame = io::make_particle_frame(particles, r.time, r.step);
    series_.add(frame);
    if (!particles.fibres.empty()) {
      if (!fibre_series_) {
        fibre_series_ = std::make_unique<io::FibreSeries>(dir_, "fibres");
        orientation_series_ = std::make_unique<io::ImageSeries>(dir_, "orientation");
      }
      const auto fibres = io::make_fibre_frame(particles, domain_, r.time, r.step);
      fibre_series_->add(fibres);
      // The orientation-tensor field of this frame (postproc/orientation_field), written beside it.
      const auto field = postproc::orientation_field(postproc::fibre_set(fibres, run_), postproc::mix_sample(frame, run_),
                                                     run_.orientation_grid());
      orientation_series_->add(postproc::orientation_image(field, r.time));
    }
  }
  bool checkpoint_due() override {
    return checkpoint_every_ > 0.0 && std::chrono::duration<double>(std::chrono::steady_clock::now() - last_checkpoint_).count() >= checkpoint_every_;
  }
  void on_checkpoint(const ParticleSet<D>& particles, const SimulationState& state) override {
    last_checkpoint_path_ = checkpoints_.save(run_.scene.name, particles, state);
    last_checkpoint_ = std::chrono::steady_clock::now();
  }
  bool stop_requested() override { return stop_signal != 0; }
  void on_retry(const std::string& what) override {
    progress_.message("fibresph: warning: " + what);
    ++retries_;
  }
  void on_spill(const std::string& what) override {
    // A splash can spill in many steps: the first few are told, the rest are in metrics.csv.
    constexpr int told = 5;
    if (spills_ < told) progress_.message("fibresph: note: " + what);
    if (++spills_ == told) progress_.message("fibresph: note: further spills are counted in metrics.csv (spilled_fraction) only");
  }
  int retries() const { return retries_; }
  const io::ParticleSeries& series() const { return series_; }
  const fs::path& last_checkpoint() const { return last_checkpoint_path_; }

 private:
  io::ParticleSeries series_;
  io::MetricsWriter metrics_;
  postproc::SceneMetrics<D> scene_metrics_;
  Progress& progress_;
  fs::path dir_;
  Domain<D> domain_;
  const postproc::RunDescription& run_;
  std::unique_ptr<io::FibreSeries> fibre_series_;  // only for a scene with fibres
  std::unique_ptr<io::ImageSeries> orientation_series_;
  io::CheckpointStore checkpoints_;
  double checkpoint_every_;
  std::chrono::steady_clock::time_point last_checkpoint_ = std::chrono::steady_clock::now();
  fs::path last_checkpoint_path_;
  int retries_ = 0;
  int spills_ = 0;
};

// DIR/instability.json: what went wrong, where, and the last good state of the particles named.
template <int D>
fs::path write_diagnostics(const fs::path& dir, const InstabilityError& error, const ParticleSet<D>& particles) {
  nlohmann::json d;
  d["step"] = error.step();
  d["time"] = error.time();
  d["quantity"] = error.quantity();
  d["message"] = error.what();
  d["particles"] = nlohmann::json::array();
  for (int i : error.particles()) {
    if (i < 0 || i >= particles.size()) continue;
    nlohmann::json p;
    p["index"] = i;
    p["kind"] = to_string(particles.kind[i]);
    std::vector<double> x(D), u(D);
    for (int k = 0; k < D; ++k) {
      x[k] = particles.position(k, i);
      u[k] = particles.velocity(k, i);
    }
    p["position_last_good"] = x;
    p["velocity_last_good"] = u;
    p["pressure_last_good"] = particles.pressure[i];
    if (i < particles.fluid_count) p["free_surface"] = particles.free_surface[i] != 0;
    d["particles"].push_back(p);
  }
  const fs::path path = dir / "instability.json";
  io::write_text_atomically(path, d.dump(2) + "\n");
  return path;
}

// A folder that holds a previous run is only reused with --overwrite.
void prepare_folder(const fs::path& dir, bool overwrite) {
  const char* owned[] = {"particles.pvd", "particles", "fibres.pvd", "fibres", "orientation.pvd", "orientation",
                         "metrics.csv", "scene.json", "fill.csv", "fibre_history.csv", "wall_distance.csv",
                         "sections.csv", "images", "plots", "report.html", "checkpoint", "instability.json"};
  bool previous = false;
  for (const char* name : owned) previous = previous || fs::exists(dir / name);
  if (previous && !overwrite)
    throw io::SceneError("output folder '" + dir.string() +
                         "' already holds a run (particles.pvd, metrics.csv); pass --overwrite or choose another --out");
  if (fs::exists(dir) && !fs::is_directory(dir))
    throw io::SceneError("output path '" + dir.string() + "' exists and is not a folder");
  if (previous)
    for (const char* name : owned) fs::remove_all(dir / name);
  fs::create_directories(dir);
}

// Before the run: the folder takes a file, and has room for the first frames and checkpoints. A
// frame holds about 100 bytes per particle before compression, a checkpoint about 200: three of
// each.
void check_room(const fs::path& dir, int particles) {
  const fs::path probe = dir / ".fibresph_write_test";
  {
    std::FILE* f = std::fopen(probe.c_str(), "w");
    const bool ok = f && std::fputs("test\n", f) >= 0;
    if (f) std::fclose(f);
    fs::remove(probe);
    if (!ok) throw io::SceneError("output folder '" + dir.string() + "' is not writable");
  }
  const double needed = 3.0 * particles * (100.0 + 200.0);
  const auto space = fs::space(dir);
  if (static_cast<double>(space.available) < needed)
  {
    char text[200];
    std::snprintf(text, sizeof text, "' has %.1f MB free; the first frames and checkpoints of %d particles need about %.1f MB",
                  static_cast<double>(space.available) / 1e6, particles, needed / 1e6);
    throw io::SceneError("output folder '" + dir.string() + text);
  }
}

// Where a run starts: a new run's seeded case, or a resumed run's newest valid checkpoint.
template <int D>
struct RunStart {
  io::SceneSetup<D> setup;
  ParticleSet<D> particles;
  SimulationState state;
  io::MetricsParts metrics;  // metrics.csv's optional columns
};

// A checkpoint's boundary particles belong to walls of the scene's wall table (a scene.json edited
// after the run was started may have fewer).
template <int D>
void check_walls_of(const ParticleSet<D>& particles, const io::SceneSetup<D>& setup, const fs::path& dir) {
  for (int w : particles.wall_index)
    if (w < 0 || w >= static_cast<int>(setup.settings.walls.size()))
      throw io::CheckpointError("the checkpoint in '" + dir.string() + "' has particles of wall " + std::to_string(w) +
                                ", but its scene.json has " + std::to_string(setup.settings.walls.size()) + " walls");
}

// Everything that can refuse the input happens here, before the output folder is touched (a new
// run: seeds the scene, then prepares the folder). Returns 0, or exit status 2 with the reason
// on stderr.
template <int D>
int prepare_start(const io::Scene& scene, const fs::path& dir, const RunOptions& options, bool resume, RunStart<D>& start) {
  try {
    if (resume) {
      start.setup = io::make_setup<D>(scene);
      std::vector<std::string> refused;
      auto checkpoint = io::CheckpointStore(dir).newest_valid<D>(&refused);
      for (const auto& why : refused) std::fprintf(stderr, "fibresph: warning: %s; using an older one\n", why.c_str());
      if (checkpoint.scene_name != scene.name)
        throw io::SceneError("checkpoint of scene '" + checkpoint.scene_name + "' in a run folder of scene '" + scene.name + "'");
      start.particles = std::move(checkpoint.particles);
      start.state = checkpoint.state;
      check_walls_of(start.particles, start.setup, dir);
      start.metrics = io::metrics_parts(start.setup.settings, start.particles);
    } else {
      auto seeded = io::make_case<D>(scene);
      start.setup = std::move(seeded.setup);
      start.particles = std::move(seeded.particles);
      start.metrics = seeded.metrics;
      prepare_folder(dir, options.overwrite);
      check_room(dir, start.particles.size());
    }
  } catch (const io::CheckpointError& error) {
    std::fprintf(stderr, "fibresph: error: %s\n", error.what());
    return 2;
  } catch (const io::SceneError& error) {
    std::fprintf(stderr, "fibresph: error: %s\n", error.what());
    return 2;
  } catch (const std::invalid_argument& error) {
    std::fprintf(stderr, "fibresph: error: scene '%s': %s\n", scene.source.c_str(), error.what());
    return 2;
  } catch (const fs::filesystem_error& error) {
    std::fprintf(stderr, "fibresph: error: %s\n", error.what());
    return 2;
  }
  return 0;
}

// "fibresph: NAME (2D): N fluid (F fibres, C constraint) (I rigid inclusions) and B boundary
// particles, T thread(s)".
template <int D>
std::string start_line(const io::Scene& scene, const SimulationSettings<D>& settings, const ParticleSet<D>& particles) {
  const int count = particles.size(), fluid = particles.fluid_count;
  const std::string fibres = particles.fibres.empty() ? std::string()
                                                      : " (" + std::to_string(particles.fibres.size()) + " fibres, " +
                                                            settings.fibre_constraint + " constraint)";
  const std::size_t bodies = particles.inclusions.size();
  const std::string inclusions =
      bodies == 0 ? std::string() : " (" + std::to_string(bodies) + " rigid inclusion" + (bodies == 1 ? ")" : "s)");
  return "fibresph: " + scene.name + " (" + std::to_string(D) + "D): " + std::to_string(fluid) + " fluid" + fibres + inclusions +
         " and " + std::to_string(count - fluid) + " boundary particles, " + std::to_string(omp_get_max_threads()) +
         " thread(s)";
}

// Runs to the end, a stop signal or a failure. Returns the exit status: 0 at the end (the caller
// reports), 3 for an instability (with instability.json), 4 for a failed write, 130 when stopped.
template <int D>
int run_to_end(Simulation<D>& simulation, RunFolderWriter<D>& writer, Progress& progress, const fs::path& dir) {
  install_stop_handlers();
  RunEnd end = RunEnd::end_time;
  try {
    end = simulation.run(writer);
  } catch (const InstabilityError& error) {
    progress.finish();
    std::fprintf(stderr, "fibresph: error: %s\n", error.what());
    const fs::path diagnostics = write_diagnostics(dir, error, simulation.particles());
    std::fprintf(stderr, "fibresph: wrote the last good frame (t = %g s) to %s and the particles named to %s\n",
                 writer.series().entries().back().time, writer.series().pvd_path().c_str(), diagnostics.c_str());
    return 3;
  } catch (const std::exception& error) {
    // A write that failed (a full disk, a lost mount): every finished frame and the last
    // checkpoint are whole, since each file is written under a temporary name and renamed.
    progress.finish();
    std::fprintf(stderr, "fibresph: error: writing the run failed at t = %g s (step %ld): %s\n", simulation.time(),
                 simulation.step_count(), error.what());
    std::fprintf(stderr, "fibresph: the frames listed in %s and the checkpoints in %s are whole; free space, then: "
                 "fibresph resume %s\n", writer.series().pvd_path().c_str(), (dir / "checkpoint").c_str(), dir.c_str());
    return 4;
  }
  progress.finish();
  if (end == RunEnd::stopped) {
    std::fprintf(stderr,
                 "fibresph: stopped by signal %d at t = %g s (step %ld); frame and checkpoint written (%s).\n"
                 "fibresph: continue with: fibresph resume %s\n",
                 static_cast<int>(stop_signal), simulation.time(), simulation.step_count(),
                 writer.last_checkpoint().c_str(), dir.c_str());
    return 130;
  }
  return 0;
}

// What the user is told at the end of a run that reached it.
template <int D>
void report_end(const Simulation<D>& simulation, const SimulationSettings<D>& settings, const RunFolderWriter<D>& writer,
                const fs::path& dir) {
  const auto& r = simulation.last_record();
  if (simulation.came_to_rest_at() >= 0.0)
    std::printf("fibresph: the mix came to rest at t = %g s (rms speed below time.rest_speed = %g m/s for %g s)\n",
                simulation.came_to_rest_at(), settings.rest_speed, settings.rest_duration);
  if (r.spilled_fraction > 0.0)
    std::printf("fibresph: %.3g %% of the mix spilled out of the domain (domain.outflow = spill)\n", 100.0 * r.spilled_fraction);
  std::printf("fibresph: done: %ld steps to t = %g s in %.1f s; ParaView files: %s (metrics: %s)\n", r.step, r.time,
              r.wall_seconds, writer.series().pvd_path().c_str(), (dir / "metrics.csv").c_str());
}

// A new run (resume == false) or a resumed one (from the newest valid checkpoint in dir).
template <int D>
int run_scene(const io::Scene& scene, const fs::path& dir, const RunOptions& options, bool resume) {
  RunStart<D> start;
  if (const int refused = prepare_start(scene, dir, options, resume, start)) return refused;
  const auto& settings = start.setup.settings;
  if (options.threads > 0) omp_set_num_threads(options.threads);
  if (!resume) io::write_text_atomically(dir / "scene.json", scene.resolved.dump(2) + "\n");
  Progress progress(settings.end_time, start.particles.size(), options.quiet);
  if (resume)
    progress.message("fibresph: resuming " + dir.string() + " from its checkpoint at t = " + std::to_string(start.state.time) +
                     " s (step " + std::to_string(start.state.step) + ")");
  progress.message(start_line(scene, settings, start.particles));
  Simulation<D> simulation(settings, std::move(start.particles));
  if (resume) simulation.restore(start.state);
  const auto description = postproc::describe_run(scene, start.setup, dir);
  // A resumed run's metrics.csv goes on after the checkpoint's row.
  if (resume) io::truncate_metrics(dir / "metrics.csv", start.state.step);
  RunFolderWriter<D> writer(dir, settings.domain, description, progress, options.checkpoint_every,
                            resume ? start.state.time : -1.0, start.metrics, postproc::SceneMetrics<D>(start.setup));
  if (const int status = run_to_end(simulation, writer, progress, dir)) return status;
  // The run folder's statistics (fill.csv, fibre_history.csv, wall_distance.csv, sections.csv),
  // read back from the files just written, as `fibresph postprocess` would.
  postproc::postprocess_run(description, false);
  if (!options.quiet) report_end(simulation, settings, writer, dir);
  return 0;
}

}  // namespace

int run_command(const RunOptions& options) {
  io::Scene scene;
  fs::path dir;
  try {
    scene = io::load_scene(options.scene, options.overrides);
    dir = options.out.empty() ? fs::path("runs") / scene.name : fs::path(options.out);
  } catch (const io::SceneError& error) {
    std::fprintf(stderr, "fibresph: error: %s\n", error.what());
    return 2;
  }
  return scene.dimension == 2 ? run_scene<2>(scene, dir, options, false) : run_scene<3>(scene, dir, options, false);
}

int resume_command(const ResumeOptions& options) {
  io::Scene scene;
  const fs::path dir(options.dir);
  try {
    if (!fs::is_regular_file(dir / "scene.json"))
      throw io::SceneError("'" + dir.string() + "' is not a run folder (it has no scene.json)");
    scene = io::load_scene((dir / "scene.json").string());
  } catch (const io::SceneError& error) {
    std::fprintf(stderr, "fibresph: error: %s\n", error.what());
    return 2;
  }
  RunOptions run;
  run.threads = options.threads;
  run.quiet = options.quiet;
  run.checkpoint_every = options.checkpoint_every;
  return scene.dimension == 2 ? run_scene<2>(scene, dir, run, true) : run_scene<3>(scene, dir, run, true);
}

}  // namespace fibresph::app
