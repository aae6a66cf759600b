#include "app/run_command.hpp"

#include <omp.h>

#include <cstdio>
#include <filesystem>
#include <memory>

#include "app/progress.hpp"
#include "io/atomic_file.hpp"
#include "io/metrics.hpp"
#include "io/scene.hpp"
#include "io/vtk_writers.hpp"
#include "sim/simulation.hpp"

namespace fibresph::app {

namespace fs = std::filesystem;

namespace {

// Writes frames and metrics of a running simulation into the run folder.
template <int D>
class RunFolderWriter final : public SimulationObserver<D> {
 public:
  RunFolderWriter(const fs::path& dir, Progress& progress)
      : series_(dir, "particles"), metrics_(dir / "metrics.csv"), progress_(progress) {}
  void on_step(const StepRecord& r) override {
    metrics_.write(r);
    progress_.update(r.time, r.step, r.dt, r.wall_seconds);
  }
  void on_frame(const ParticleSet<D>& particles, const StepRecord& r, bool) override {
    series_.add(io::make_particle_frame(particles, r.time, r.step));
  }
  const io::ParticleSeries& series() const { return series_; }

 private:
  io::ParticleSeries series_;
  io::MetricsWriter metrics_;
  Progress& progress_;
};

template <int D>
int run_scene(const io::Scene& scene, const fs::path& dir, const RunOptions& options) {
  auto setup = io::make_setup<D>(scene);
  ParticleSet<D> particles = geometry::seed_particles(setup.seeding);
  const int count = particles.size();
  const int fluid = particles.fluid_count;
  Simulation<D> simulation(setup.settings, std::move(particles));
  Progress progress(setup.settings.end_time, count, options.quiet);
  progress.message("fibresph: " + scene.name + " (" + std::to_string(D) + "D): " + std::to_string(fluid) +
                   " fluid and " + std::to_string(count - fluid) + " boundary particles, " +
                   std::to_string(omp_get_max_threads()) + " thread(s)");
  RunFolderWriter<D> writer(dir, progress);
  try {
    simulation.run(writer);
  } catch (const InstabilityError& error) {
    progress.finish();
    std::fprintf(stderr, "fibresph: error: %s\n", error.what());
    std::fprintf(stderr, "fibresph: wrote the last good frame (t = %g s) to %s\n",
                 writer.series().entries().back().time, writer.series().pvd_path().c_str());
    return 3;
  }
  progress.finish();
  const auto& r = simulation.last_record();
  if (!options.quiet)
    std::printf("fibresph: done: %ld steps to t = %g s in %.1f s; ParaView files: %s (metrics: %s)\n", r.step, r.time,
                r.wall_seconds, writer.series().pvd_path().c_str(), (dir / "metrics.csv").c_str());
  return 0;
}

// A folder that holds a previous run is only reused with --overwrite.
void prepare_folder(const fs::path& dir, bool overwrite) {
  const char* owned[] = {"particles.pvd", "particles", "metrics.csv", "scene.json"};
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

}  // namespace

int run_command(const RunOptions& options) {
  io::Scene scene;
  fs::path dir;
  try {
    scene = io::load_scene(options.scene, options.overrides);
    dir = options.out.empty() ? fs::path("runs") / scene.name : fs::path(options.out);
    prepare_folder(dir, options.overwrite);
  } catch (const io::SceneError& error) {
    std::fprintf(stderr, "fibresph: error: %s\n", error.what());
    return 2;
  } catch (const fs::filesystem_error& error) {
    std::fprintf(stderr, "fibresph: error: %s\n", error.what());
    return 2;
  }
  if (options.threads > 0) omp_set_num_threads(options.threads);
  io::write_text_atomically(dir / "scene.json", scene.resolved.dump(2) + "\n");
  return scene.dimension == 2 ? run_scene<2>(scene, dir, options) : run_scene<3>(scene, dir, options);
}

}  // namespace fibresph::app
