#include "bench_cases.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <stdexcept>
#include <cmath>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <type_traits>

#include "casting_history.hpp"
#include "io/case.hpp"
#include "saved_reference.hpp"
#include "postproc/scene_metrics.hpp"
#include "postproc/poiseuille_reference.hpp"
#include "postproc/surge_front.hpp"
#include "io/example_cases.hpp"

namespace fibresph::bench {

namespace {

using clock = std::chrono::steady_clock;

struct Variant {
  std::string name;
  std::vector<std::string> overrides;
  bool extrapolate = false;  // explicit viscosity: a short run, extrapolated to the whole one
  double finest_r0 = 0.0;    // levels of smaller r0 are not run with this variant (too slow to be worth it)
};

std::vector<Variant> selected(const std::vector<Variant>& all, const Options& options) {
  if (options.variants.empty()) return all;
  std::vector<Variant> chosen;
  for (const auto& v : all)
    if (std::find(options.variants.begin(), options.variants.end(), v.name) != options.variants.end())
      chosen.push_back(v);
  return chosen;
}

std::vector<std::string> joined(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

std::string r0_text(double r0) {
  char text[32];
  std::snprintf(text, sizeof text, "r0 = %.4g mm", 1e3 * r0);
  return text;
}

std::string level_name(int level) { return std::to_string(level); }
std::string level_name(double r0) { return r0_text(r0); }

// The resident-set high-water mark: Linux resets it when 5 is written to clear_refs, so that each
// run measures its own peak.
void reset_peak_memory() { std::ofstream("/proc/self/clear_refs") << "5"; }

double peak_memory_mb() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  return std::nan("");
}

// A run measured over its first steps (the explicit scheme's), extrapolated to `simulated`
// seconds: steps from the mean dt reached, wall time from the cost per step.
void extrapolate(Measurement& m, double simulated) {
  const long measured = m.steps;
  const double cost_per_step = m.wall_seconds / std::max<long>(measured, 1);
  m.steps = static_cast<long>(std::ceil(simulated / m.mean_dt));
  m.simulated = simulated;
  m.wall_seconds = cost_per_step * m.steps;
  m.extrapolated = true;
  char note[96];
  std::snprintf(note, sizeof note, "%ld steps measured, dt %.3g s", measured, m.mean_dt);
  m.note = note;
}

// The phases' shares of their total, largest first, those under 1 % left out.
std::string profile_text(const StepPhases& p) {
  const double total = p.total();
  if (!(total > 0.0)) return "";
  std::vector<std::pair<double, const char*>> parts = {
      {p.neighbours, "neighbours"}, {p.surface, "surface"},     {p.rheology, "rheology"},
      {p.viscous, "viscous"},       {p.ppe_assembly, "PPE set-up"}, {p.ppe_solve, "PPE solve"},
      {p.corrector, "corrector"},   {p.shifting, "shifting"},   {p.other, "other"}};
  std::sort(parts.begin(), parts.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::string text;
  for (const auto& [seconds, name] : parts) {
    if (seconds < 0.01 * total) continue;
    char part[48];
    std::snprintf(part, sizeof part, "%s%s %.0f %%", text.empty() ? "" : ", ", name, 100.0 * seconds / total);
    text += part;
  }
  return text;
}

// Counts what a run costs: steps, solver iterations, wall time and peak memory, at a thread count.
class Meter {
 public:
  explicit Meter(int threads) : threads_(threads) {
    omp_set_num_threads(threads);
    reset_peak_memory();
    start_ = clock::now();
  }

  template <int D>
  void step(Simulation<D>& sim, double max_dt) {
    sim.step(max_dt);
    count(sim.last_record());
  }
  void count(const StepRecord& record) {
    ++steps_;
    ppe_ += record.ppe_iterations;
    viscous_ += record.viscous_iterations;
    phases_ += record.phases;
  }
  template <int D>
  void advance(Simulation<D>& sim, double until) {
    while (sim.time() < until - 1e-12 && sim.came_to_rest_at() < 0.0) step(sim, until - sim.time());
  }

  // Fills the cost columns for `simulated` seconds of `particles` particles.
  void finish(Measurement& m, int particles, double simulated) const {
    m.wall_seconds = std::chrono::duration<double>(clock::now() - start_).count();
    m.particles = particles;
    m.steps = steps_;
    m.simulated = simulated;
    m.mean_dt = steps_ > 0 ? simulated / steps_ : 0.0;
    m.particle_steps_per_second = m.wall_seconds > 0 ? particles * static_cast<double>(steps_) / m.wall_seconds : 0.0;
    m.ppe_iterations_per_step = steps_ > 0 ? static_cast<double>(ppe_) / steps_ : 0.0;
    m.viscous_iterations_per_step = steps_ > 0 ? static_cast<double>(viscous_) / steps_ : 0.0;
    m.peak_memory_mb = peak_memory_mb();
    m.threads = threads_;
    m.profile = profile_text(phases_);
  }

  // The explicit scheme's run, measured over its first steps and extrapolated to `simulated`
  // seconds (extrapolate below).
  void finish_extrapolated(Measurement& m, int particles, double measured_time, double simulated) const {
    finish(m, particles, measured_time);
    extrapolate(m, simulated);
  }

 private:
  int threads_;
  clock::time_point start_;
  long steps_ = 0, ppe_ = 0, viscous_ = 0;
  StepPhases phases_;
};

template <class Level, class RunOne>
std::vector<Measurement> sweep(const std::string& case_name, const Options& options, const std::vector<Variant>& variants,
                               const std::vector<Level>& levels, RunOne run_one) {
  std::vector<Measurement> rows;
  for (const auto& variant : selected(variants, options))
    for (const Level& level : levels)
      for (int threads : options.threads) {
        if constexpr (std::is_floating_point_v<Level>)
          if (level < variant.finest_r0) continue;
        Measurement m;
        try {
          m = run_one(variant, level, threads);
        } catch (const std::exception& e) {
          // A run that goes unstable is a result of the sweep, not the end of it.
          m = Measurement{};
          m.case_name = case_name;
          m.threads = threads;
          m.level = level_name(level);
          m.note = std::string("failed: ") + e.what();
        }
        m.variant = variant.name;
        if (options.report) options.report(m);
        rows.push_back(m);
      }
  return rows;
}

// The r0 levels of a case swept in r0, and of its reference: the command line's, or the case's own.
std::vector<double> r0_levels(const Options& options, std::vector<double> full, std::vector<double> smallest) {
  if (!options.levels.empty()) return options.levels;
  return options.smallest ? smallest : full;
}
double reference_level(const Options& options, const std::vector<double>& levels) {
  return options.reference_r0 > 0.0 ? options.reference_r0 : *std::min_element(levels.begin(), levels.end()) / 2;
}

// The row of a case's reference run, before it is measured.
Measurement reference_row(const std::string& case_name, const std::string& error_name,
                          const std::string& error2_name, double reference_r0) {
  Measurement row;
  row.case_name = case_name;
  row.variant = "reference";
  row.error_name = error_name;
  row.error2_name = error2_name;
  row.level = r0_text(reference_r0);
  row.reference = true;
  return row;
}

long explicit_steps(const Options& options, long fallback) {
  return options.explicit_steps > 0 ? options.explicit_steps : options.smallest ? fallback / 10 : fallback;
}

// A saved reference's cost as the reference row, its note saying where it came from.
void read_saved_cost(const SavedReference& saved, const std::string& file, Measurement& row) {
  const Measurement base = row;
  row = saved.cost;
  row.case_name = base.case_name;
  row.variant = base.variant;
  row.level = base.level;
  row.error_name = base.error_name;
  row.error2_name = base.error2_name;
  row.reference = true;
  row.note = "saved reference " + file + " (" + saved.provenance + "; " + saved.cost.note + ")";
}

// Writes the case's reference to --save-references DIR, named by case and r0; one read from a
// saved file is written as it was read (its provenance is the bench run that measured it).
void save_if_asked(const Options& options, double r0, const SavedReference& saved) {
  if (options.save_references.empty()) return;
  const auto file = std::filesystem::path(options.save_references) / reference_file_name(saved.case_name, r0);
  save_reference(file, saved);
  std::printf("saved the %s reference in %s\n", saved.case_name.c_str(), file.c_str());
}

// A reference measured in this bench run (or read from a run folder), as a saved reference.
SavedReference measured_reference(const Options& options, const std::string& case_name, const nlohmann::json& scene,
                                  const Measurement& row, const nlohmann::json& result) {
  SavedReference saved;
  saved.case_name = case_name;
  saved.scene = scene;
  saved.cost = row;
  saved.result = result;
  saved.provenance = options.provenance;
  return saved;
}

// --- Bingham plane Poiseuille --------------------------------------------------------------------

double l2_error(const ParticleSet<2>& q, const postproc::BinghamPoiseuille& ref) {
  double num = 0, den = 0;
  for (int a = 0; a < q.fluid_count; ++a) {
    const double u = ref.velocity(q.position(1, a));
    num += std::pow(q.velocity(0, a) - u, 2);
    den += u * u;
  }
  return std::sqrt(num / den);
}

std::vector<Measurement> poiseuille(const Options& options) {
  const std::vector<int> levels = options.smallest ? std::vector<int>{20} : std::vector<int>{20, 40, 80};
  const std::vector<Variant> variants = {
      {"implicit", {"viscosity.scheme=implicit"}},
      {"implicit_morris", {"viscosity.scheme=implicit", "viscosity.stress_form_weight=0"}},
      {"implicit_geometric", {"viscosity.scheme=implicit", "viscosity.stress_form_weight=0", "viscosity.pair_mean=pair_strain_geometric"}},
      {"implicit_amg", {"viscosity.scheme=implicit", "pressure.solver=amg_pcg", "viscosity.solver=amg_pcg"}},
      {"implicit_cholmod", {"viscosity.scheme=implicit", "pressure.solver=cholmod", "viscosity.solver=cholmod"}},
      {"explicit", {"viscosity.scheme=explicit"}, true}};
  const double end = 1.0;
  return sweep("poiseuille", options, variants, levels, [&](const Variant& variant, int across, int threads) {
    const io::PoiseuilleChannel channel{across, 0.25, io::PoiseuilleChannel::tau0};
    const postproc::BinghamPoiseuille ref(channel.body_force(), channel.H, channel.eta, channel.tau0, channel.m);
    Measurement m;
    m.case_name = "poiseuille";
    m.level = std::to_string(across) + " across";
    m.error_name = "L2 velocity";
    if (!variant.extrapolate) {
      auto sim = io::make_simulation<2>("poiseuille_bingham_2d.json", joined(channel.overrides(), variant.overrides));
      Meter meter(threads);
      meter.advance(*sim, end);
      meter.finish(m, sim->particles().fluid_count, sim->time());
      m.error = l2_error(sim->particles(), ref);
      return m;
    }
    // Explicit viscosity needs dt <= alpha2 r0^2 rho / (eta + m tau0) (eq. 12), about 1e-8 s here:
    // it starts from the implicit steady state (not timed) and its cost is extrapolated to t = 1 s.
    omp_set_num_threads(threads);
    auto steady = io::make_simulation<2>("poiseuille_bingham_2d.json", channel.overrides());
    steady->advance(end);
    auto sim = io::make_simulation<2>("poiseuille_bingham_2d.json", joined(channel.overrides(), variant.overrides));
    sim->particles().position = steady->particles().position;
    sim->particles().velocity = steady->particles().velocity;
    Meter meter(threads);
    for (long s = explicit_steps(options, 2000); s > 0; --s) meter.step(*sim, end);
    meter.finish_extrapolated(m, sim->particles().fluid_count, sim->time(), end);
    m.error = l2_error(sim->particles(), ref);
    m.note += ", from the implicit steady state";
    return m;
  });
}

// --- Newtonian dam break against Martin & Moyce --------------------------------------------------

// Worst relative front error for T <= 3 after the best constant shift of at most 0.2 (as the
// validation test measures it).
double martin_moyce_error(const std::vector<double>& T, const std::vector<double>& Z) {
  double best = 1e9;
  for (double shift = -0.2; shift <= 0.2 + 1e-12; shift += 0.01) {
    double worst = 0.0;
    for (const auto& [t_ref, z_ref] : postproc::martin_moyce_front()) {
      if (t_ref > 3.0 || t_ref + shift < 0.0) continue;
      worst = std::max(worst, std::abs(postproc::interpolate(T, Z, t_ref + shift) - z_ref) / z_ref);
    }
    best = std::min(best, worst);
  }
  return best;
}

const std::vector<Variant>& dam_break_variants() {
  static const std::vector<Variant> variants = {
      {"default", {}},
      {"implicit_viscosity", {"viscosity.scheme=implicit"}},
      // A larger CFL coefficient (the peers' dam break runs in 0.66 times the steps at 0.5), and
      // the PPE's tolerance in flow as tight as at rest (the default before session 30).
      {"alpha0.3", {"time.alpha1=0.3"}},  // the default's coefficient (the scene takes 0.2)
      {"alpha0.5", {"time.alpha1=0.5"}},
      {"cfl_absolute", {"time.cfl_speed=absolute"}},  // the paper's V_max (the default before session 31)
      {"flow_tol1e-8", {"pressure.flow_tolerance=1e-8"}},
      {"amg_pcg", {"pressure.solver=amg_pcg"}},
      {"amg_one_sweep", {"pressure.solver=amg_pcg", "pressure.laplacian_correction=false"}},
      {"cholmod", {"pressure.solver=cholmod"}}};
  return variants;
}

std::vector<Measurement> dam_break(const Options& options) {
  const auto levels = r0_levels(options, {0.01, 0.005, 0.0025}, {0.01});
  return sweep("dam_break", options, dam_break_variants(), levels, [&](const Variant& variant, double r0, int threads) {
    auto sim = io::make_simulation<2>(
        "dam_break_2d.json", joined({"time.end=1", io::assignment("resolution.r0", r0)}, variant.overrides));
    const double a = 0.1, time_scale = std::sqrt(2 * 9.81 / a);
    std::vector<double> T, Z;
    Meter meter(threads);
    for (double t = 0.0; t <= 0.235; t += 0.0025) {
      meter.advance(*sim, t);
      const auto& q = sim->particles();
      T.push_back(sim->time() * time_scale);
      Z.push_back(postproc::surge_front<2>(q.position.leftCols(q.fluid_count), 0, r0) / a);
    }
    meter.advance(*sim, 1.0);
    Measurement m;
    m.case_name = "dam_break";
    m.level = r0_text(r0);
    meter.finish(m, sim->particles().fluid_count, sim->time());
    m.error_name = "front vs Martin & Moyce";
    m.error = martin_moyce_error(T, Z);
    return m;
  });
}

// --- Hydrostatic tank -------------------------------------------------------------------------

std::vector<Measurement> hydrostatic(const Options& options) {
  const std::vector<int> levels = options.smallest ? std::vector<int>{16} : std::vector<int>{16, 32, 64};
  const std::vector<Variant> variants = {{"default", {}},
                                         {"amg_pcg", {"pressure.solver=amg_pcg"}},
                                         {"cholmod", {"pressure.solver=cholmod"}},
                                         {"plain_projection", {"pressure.scheme=plain"}}};
  return sweep("hydrostatic", options, variants, levels, [&](const Variant& variant, int deep, int threads) {
    const double H = 0.4, g = 9.81, rho = 1000.0, r0 = H / deep;
    auto sim = io::make_simulation<2>("hydrostatic_tank_2d.json",
                                           joined({io::assignment("resolution.r0", r0)}, variant.overrides));
    const double time_scale = std::sqrt(H / g);
    double worst_speed = 0.0;
    Meter meter(threads);
    for (int k = 1; k <= 10; ++k) {
      meter.advance(*sim, 5.0 * k * time_scale);
      const auto& q = sim->particles();
      for (int b = 0; b < q.fluid_count; ++b) worst_speed = std::max(worst_speed, q.velocity.col(b).norm());
    }
    Measurement m;
    m.case_name = "hydrostatic";
    m.level = std::to_string(deep) + " particles deep";
    meter.finish(m, sim->particles().fluid_count, sim->time());
    const auto& q = sim->particles();
    double bottom = 0.0;
    int count = 0;
    for (int b = 0; b < q.fluid_count; ++b)
      if (q.position(1, b) < r0) {
        bottom += q.pressure[b];
        ++count;
      }
    bottom = bottom / std::max(count, 1) + rho * g * r0 / 2;
    m.error_name = "bottom pressure";
    m.error = std::abs(bottom - rho * g * H) / (rho * g * H);
    m.error2_name = "max speed / sqrt(gH)";
    m.error2 = worst_speed / std::sqrt(g * H);
    return m;
  });
}

// --- The paper's square-mould casting with fibres ---------------------------------------------

// Counts the steps and samples the fill fraction at every output frame (the scene's 0.05 s).
struct CastObserver : SimulationObserver<2> {
  CastObserver(Meter& m, const postproc::CastingMetrics& c, CastingHistory& h) : meter(m), metrics(c), history(h) {}
  void on_step(const ParticleSet<2>&, const StepRecord& record) override { meter.count(record); }
  void on_frame(const ParticleSet<2>& particles, const StepRecord& record, bool) override {
    history.time.push_back(record.time);
    history.fill.push_back(metrics.sample(particles).mould_fill_fraction);
  }
  Meter& meter;
  const postproc::CastingMetrics& metrics;
  CastingHistory& history;
};

// The casting as `fibresph run` runs it, until the mix comes to rest (or time.end); timed by `meter`.
CastingHistory cast(const io::Scene& scene, Meter& meter, Measurement& m) {
  auto seeded = io::make_case<2>(scene);
  const auto& setup = seeded.setup;
  Simulation<2> sim(setup.settings, std::move(seeded.particles));
  const postproc::CastingMetrics metrics = postproc::casting_metrics(setup);
  CastingHistory history;
  CastObserver observer(meter, metrics, history);
  sim.run(observer);
  history.orientation_x = mould_orientation_x(sim.particles(), sim.settings().domain);
  meter.finish(m, sim.particles().fluid_count, sim.time());
  return history;
}

// Largest difference in fill fraction, the shorter history held at its last value.
double fill_difference(const CastingHistory& run, const CastingHistory& ref) {
  double worst = 0.0;
  const double until = std::max(run.time.back(), ref.time.back());
  for (double t = 0.0; t <= until + 1e-9; t += 0.05) {
    auto at = [t](const CastingHistory& h) {
      return t >= h.time.back() ? h.fill.back() : postproc::interpolate(h.time, h.fill, t);
    };
    worst = std::max(worst, std::abs(at(run) - at(ref)));
  }
  return worst;
}

std::string casting_scene(const Options& options) {
  return options.casting_scene.empty() ? io::example_path("paper/square_gap50_uhpscc1.json") : options.casting_scene;
}

// The casting's reference: a saved file (--reference casting=FILE), a run folder, read now or,
// with --wait-for-reference, after the sweep (so that the folder's run, hours, and the sweep go on
// side by side), or a run made here at the reference level.
struct CastingReference {
  const Options& options;
  io::Scene scene;
  Measurement row;
  CastingHistory history;
  std::string source;  // the file or folder given; empty: run it here
  bool from_folder = false, after_sweep = false;
  int threads = 1;
  double r0 = 0.0;

  CastingReference(const Options& o, double reference_r0, int thread_count)
      : options(o), scene(io::load_scene(casting_scene(o), {io::assignment("resolution.r0", reference_r0)})),
        row(reference_row("casting", "fill fraction vs t", "<|e_x|> at the end", reference_r0)), threads(thread_count),
        r0(reference_r0) {
    const auto given = o.references.find("casting");
    if (given != o.references.end()) source = given->second;
    from_folder = !source.empty() && std::filesystem::is_directory(source);
    after_sweep = from_folder && o.wait_for_reference;
    // A folder read after the sweep has its scene checked before anything is run.
    if (after_sweep)
      check_reference_scene(source, io::load_scene((std::filesystem::path(source) / "scene.json").string()).resolved,
                            scene.resolved);
  }

  void obtain() {
    SavedReference saved;
    if (!source.empty() && !from_folder) {
      saved = load(source);
    } else {
      nlohmann::json resolved = scene.resolved;
      if (from_folder) {
        if (after_sweep)
          wait_for_casting_run(source, scene, [](const std::string& text) {
            std::printf("%s\n", text.c_str());
            std::fflush(stdout);
          });
        history = read_casting_run(source, scene, row);
        resolved = io::load_scene((std::filesystem::path(source) / "scene.json").string()).resolved;
      } else {
        Meter meter(threads);
        history = cast(scene, meter, row);
        row.note = "default settings";
      }
      saved = measured_reference(options, "casting", resolved, row,
                                 {{"time", history.time}, {"fill", history.fill}, {"orientation_x", history.orientation_x}});
    }
    save_if_asked(options, r0, saved);
    if (options.report) options.report(row);
  }

 private:
  SavedReference load(const std::string& file) {
    SavedReference saved = load_reference(file, "casting", scene.resolved);
    read_saved_cost(saved, file, row);
    try {
      history.time = saved.result.at("time").get<std::vector<double>>();
      history.fill = saved.result.at("fill").get<std::vector<double>>();
      // NaN (no fibre in the mould) is written as null
      const auto& orientation = saved.result.at("orientation_x");
      history.orientation_x = orientation.is_null() ? std::nan("") : orientation.get<double>();
    } catch (const nlohmann::json::exception& e) {
      throw std::runtime_error("reference '" + file + "': result is incomplete: " + e.what());
    }
    if (history.time.empty() || history.time.size() != history.fill.size())
      throw std::runtime_error("reference '" + file + "': result.time and result.fill must be of equal, non-zero length");
    return saved;
  }
};

// One run of the casting sweep. The explicit scheme (dt <= alpha2 r0^2 rho / (eta + m tau0), about
// 1e-10 s) runs its first steps, to be extrapolated to the reference's filling time.
Measurement casting_run(const Options& options, const Variant& variant, double r0, int threads, CastingHistory& history) {
  Measurement m;
  m.case_name = "casting";
  m.level = r0_text(r0);
  m.error_name = "fill fraction vs t";
  m.error2_name = "<|e_x|> at the end";
  const io::Scene scene = io::load_scene(casting_scene(options), joined({io::assignment("resolution.r0", r0)}, variant.overrides));
  Meter meter(threads);
  if (!variant.extrapolate) {
    history = cast(scene, meter, m);
    return m;
  }
  auto seeded = io::make_case<2>(scene);
  Simulation<2> sim(seeded.setup.settings, std::move(seeded.particles));
  for (long s = explicit_steps(options, 2000); s > 0; --s) meter.step(sim, 1.0);
  meter.finish(m, sim.particles().fluid_count, sim.time());
  return m;
}

void take_casting_errors(Measurement& m, const CastingHistory& run, const CastingHistory& ref) {
  m.error = fill_difference(run, ref);
  m.error2 = std::abs(run.orientation_x - ref.orientation_x) / ref.orientation_x;
}

void extrapolate_to_reference(Measurement& m, const CastingHistory& ref) {
  extrapolate(m, ref.time.back());
  m.note += ", extrapolated to the reference's filling time; error not measured";
}

std::string casting_run_key(const std::string& variant, const std::string& level, int threads) {
  return variant + "|" + level + "|" + std::to_string(threads);
}

// The reference after the sweep, and each row's errors against it: a reference that stopped or
// broke leaves the sweep's rows without errors, and a reference row that says why (as a run that
// goes unstable is a row of its own).
std::vector<Measurement> rows_after_sweep(const Options& options, CastingReference& ref, const std::vector<Measurement>& measured,
                                          const std::map<std::string, CastingHistory>& histories,
                                          const std::set<std::string>& extrapolated) {
  bool have_reference = true;
  try {
    ref.obtain();
  } catch (const std::exception& e) {
    have_reference = false;
    ref.row.note = std::string("failed: ") + e.what();
    if (options.report) options.report(ref.row);
  }
  std::vector<Measurement> rows{ref.row};
  for (Measurement m : measured) {
    const std::string k = casting_run_key(m.variant, m.level, m.threads);
    if (extrapolated.count(k)) {
      if (have_reference)
        extrapolate_to_reference(m, ref.history);
      else
        m.note = "first " + std::to_string(m.steps) + " steps only: no reference filling time to extrapolate to";
    } else if (const auto h = histories.find(k); h != histories.end() && have_reference) {
      take_casting_errors(m, h->second, ref.history);
    }
    rows.push_back(m);
  }
  return rows;
}

std::vector<Measurement> casting(const Options& options) {
  // 2 h < L: the fibre's ends may not be neighbours, so r0 < 30 mm / 2.6.
  const auto levels = r0_levels(options, {0.01, 0.005, 0.0025}, {0.01});
  const std::vector<Variant> variants = {
      {"default", {}},
      {"morris", {"viscosity.stress_form_weight=0"}},
      // The paper's iterated penalty forces re-solve the step until every fibre holds its length:
      // 10 times the defaults' wall time at r0 = 10 mm (docs/benchmarks.md), so not run finer.
      {"penalty", {"fibres.constraint=penalty"}, false, 0.0075},
      {"amg_pcg", {"pressure.solver=amg_pcg", "viscosity.solver=amg_pcg"}},
      // A short time.end: the scene check refuses an explicit run of more than 1e9 steps.
      {"explicit", {"viscosity.scheme=explicit", "time.end=1e-4"}, true}};
  const int threads = *std::max_element(options.threads.begin(), options.threads.end());
  CastingReference ref(options, reference_level(options, levels), threads);
  if (!ref.after_sweep) ref.obtain();
  // With the reference read after the sweep, each run's history (or, for the explicit scheme, that
  // it is to be extrapolated) is kept by variant, level and threads, and the errors are taken once
  // the reference is there; otherwise they are taken at once (and printed with the run).
  auto key = casting_run_key;
  std::map<std::string, CastingHistory> histories;
  std::set<std::string> extrapolated;
  const auto measured = sweep("casting", options, variants, levels, [&](const Variant& variant, double r0, int t) {
    CastingHistory run;
    Measurement m = casting_run(options, variant, r0, t, run);
    if (ref.after_sweep && variant.extrapolate)
      extrapolated.insert(key(variant.name, m.level, t));
    else if (ref.after_sweep)
      histories[key(variant.name, m.level, t)] = run;
    else if (variant.extrapolate)
      extrapolate_to_reference(m, ref.history);
    else
      take_casting_errors(m, run, ref.history);
    return m;
  });
  if (!ref.after_sweep) {
    std::vector<Measurement> rows{ref.row};
    rows.insert(rows.end(), measured.begin(), measured.end());
    return rows;
  }
  return rows_after_sweep(options, ref, measured, histories, extrapolated);
}

// --- The peers' dam break (4 m tank, 1.5 m column) ----------------------------------------------

struct PeerResult {
  double arrival = 0.0, run_up = 0.0;
};

PeerResult peer_run(const std::vector<std::string>& overrides, double r0, Meter& meter, Measurement& m) {
  auto sim = io::make_simulation<2>("dam_break_peer_2d.json", joined({io::assignment("resolution.r0", r0)}, overrides));
  PeerResult result;
  const double far_wall = 4.0 - 2.0 * r0;
  double last_time = 0.0, last_front = 1.5;
  for (double t = 0.01; t <= 1.0 + 1e-9; t += 0.01) {
    meter.advance(*sim, t);
    const auto& q = sim->particles();
    const double front = postproc::surge_front<2>(q.position.leftCols(q.fluid_count), 0, r0);
    // The arrival between two samples, interpolated linearly in the front position.
    if (result.arrival == 0.0 && front >= far_wall)
      result.arrival = last_time + (sim->time() - last_time) * (far_wall - last_front) / std::max(front - last_front, 1e-12);
    last_time = sim->time();
    last_front = front;
  }
  // The run-up: the top of the water climbing the far wall (x > 3.9 m), by the front's rule, so
  // that spray does not count: the wall throws single particles up at twice the front's speed, and
  // they fly ballistically with no neighbour within 1.5 r0.
  const auto& q = sim->particles();
  std::vector<int> at_wall;
  for (int a = 0; a < q.fluid_count; ++a)
    if (q.position(0, a) > 3.9) at_wall.push_back(a);
  if (!at_wall.empty()) result.run_up = postproc::surge_front<2>(q.position(Eigen::all, at_wall), 1, r0);
  meter.finish(m, q.fluid_count, sim->time());
  return result;
}

// The reference's front arrival and run-up: from a saved reference file when one is given,
// otherwise run (and saved when asked). Reports its row.
PeerResult peer_reference(const Options& options, const std::vector<std::string>& settings, double reference_r0,
                          Measurement& ref_row) {
  const int threads = *std::max_element(options.threads.begin(), options.threads.end());
  const io::Scene ref_scene = io::load_scene(io::example_path("dam_break_peer_2d.json"),
                                             joined({io::assignment("resolution.r0", reference_r0)}, settings));
  PeerResult ref;
  SavedReference saved;
  if (const auto source = options.references.find("peer_dam_break"); source != options.references.end()) {
    saved = load_reference(source->second, "peer_dam_break", ref_scene.resolved);
    read_saved_cost(saved, source->second, ref_row);
    try {
      ref.arrival = saved.result.at("arrival").get<double>();
      ref.run_up = saved.result.at("run_up").get<double>();
    } catch (const nlohmann::json::exception& e) {
      throw std::runtime_error("reference '" + source->second + "': result is incomplete: " + e.what());
    }
  } else {
    Meter ref_meter(threads);
    ref = peer_run(settings, reference_r0, ref_meter, ref_row);
    ref_row.note = "amg_pcg, no Laplacian correction";
    saved = measured_reference(options, "peer_dam_break", ref_scene.resolved, ref_row,
                               {{"arrival", ref.arrival}, {"run_up", ref.run_up}});
  }
  save_if_asked(options, reference_r0, saved);
  if (options.report) options.report(ref_row);
  return ref;
}

std::vector<Variant> peer_variants(const std::vector<std::string>& one_sweep) {
  // IC-CG with the deferred Laplacian correction in every step (up to 20 PPE solves a step), the
  // defaults before session 28, is not run at 19 881 particles: from its 3969-particle runs
  // (103-160 s at 2 threads in session 12) and 2.2x the steps of 5x the particles, an estimated
  // 20-45 min, more than the rest of the sweep together.
  constexpr double corrected_finest = 0.02;
  const std::vector<std::string> old_defaults = {"pressure.solver=cg_ichol", "pressure.laplacian_correction_speed=0"};
  return {
      {"default", {}},
      // Longer steps: the scene's CFL coefficient (paper eq. 12) raised towards DFSPH's (0.4 of
      // the particle diameter), the step count the peers' timing is for.
      {"default_alpha0.2", {"time.alpha1=0.2"}},
      {"default_alpha0.3", {"time.alpha1=0.3"}},
      {"default_alpha0.4", {"time.alpha1=0.4"}},
      {"default_alpha0.5", {"time.alpha1=0.5"}},
      // The paper's V_max in eq. 12 (each particle's own speed, not its speed relative to its
      // neighbours; the default before session 31), and that on the spray too (the reach bound at
      // alpha1): what the relative speed and the spray's exemption save, and what they cost.
      {"cfl_absolute", {"time.cfl_speed=absolute"}},
      // The defaults of session 30 (commit 229e8c4), which the peer's figures were last set
      // beside: the paper's V_max and the PPE to 1e-5 in flow.
      {"defaults_at_229e8c4", {"time.cfl_speed=absolute", "pressure.flow_tolerance=1e-5"}},
      {"cfl_absolute_on_spray", {"time.cfl_speed=absolute", "time.reach_coefficient=0.3"}},
      // The reach bound tighter: each particle moves at most half a spacing a step.
      {"reach0.5", {"time.reach_coefficient=0.5"}},
      // The PPE's tolerance in flow, 1e-4 by default (since session 31): as tight as in a calm
      // step (1e-8, the default before session 30), session 30's 1e-5, and looser.
      {"flow_tol1e-8", {"pressure.flow_tolerance=1e-8"}},
      {"flow_tol1e-6", {"pressure.flow_tolerance=1e-6"}},
      {"flow_tol1e-5", {"pressure.flow_tolerance=1e-5"}},
      {"flow_tol1e-3", {"pressure.flow_tolerance=1e-3"}},
      // No Laplacian correction at all (the reference's settings).
      {"amg_one_sweep", one_sweep},
      // The reference's settings: no Laplacian correction, the paper's CFL bound (0.1 r0 / V_max).
      {"amg_one_sweep_alpha0.1", joined(one_sweep, {"time.alpha1=0.1", "time.cfl_speed=absolute"})},
      {"ic_cg", {"pressure.solver=cg_ichol"}},
      {"ic_cg_corrected_every_step", old_defaults, false, corrected_finest},
      // The defaults of the session before amg_pcg and alpha1 = 0.3 became them (commit 2f2adfe).
      {"defaults_at_2f2adfe", {"pressure.solver=cg_ichol", "viscosity.solver=cg_ichol", "time.alpha1=0.1", "time.cfl_speed=absolute"}, false,
       corrected_finest},
      {"cholmod", {"pressure.solver=cholmod"}, false, corrected_finest}};
}

std::vector<Measurement> peer_dam_break(const Options& options) {
  // r0 = 0.0237 m: 3969 particles, the peers' "about 4000"; 0.0106 m: 19881, "about 20000".
  const auto levels = r0_levels(options, {0.0474, 0.0237, 0.0106}, {0.0948});
  const double reference_r0 = reference_level(options, levels);
  Measurement ref_row = reference_row("peer_dam_break", "front arrival at the far wall", "run-up at 1 s", reference_r0);
  // The reference is run as amg_one_sweep, without the deferred Laplacian correction: it re-solves
  // the PPE up to 20 times a step and did not make this flow more accurate (docs/benchmarks.md, the
  // session-7 table: run-up 6.4 % off with it, 5.3 % without), and at 80 000 particles it would
  // take hours more. Its CFL bound is the paper's, 0.1 r0 / V_max on each particle's own
  // speed (the saved reference was run so, when that was the scene's).
  const std::vector<std::string> one_sweep = {"pressure.solver=amg_pcg", "pressure.laplacian_correction=false"};
  const PeerResult ref = peer_reference(options, joined(one_sweep, {"time.alpha1=0.1", "time.cfl_speed=absolute"}), reference_r0, ref_row);
  std::vector<Measurement> rows{ref_row};
  const std::vector<Variant> variants = peer_variants(one_sweep);
  const auto measured = sweep("peer_dam_break", options, variants, levels, [&](const Variant& variant, double r0, int t) {
    Measurement m;
    m.case_name = "peer_dam_break";
    m.level = r0_text(r0);
    Meter meter(t);
    const PeerResult run = peer_run(variant.overrides, r0, meter, m);
    m.error_name = "front arrival at the far wall";
    m.error = std::abs(run.arrival - ref.arrival) / ref.arrival;
    m.error2_name = "run-up at 1 s";
    m.error2 = std::abs(run.run_up - ref.run_up) / ref.run_up;
    char note[96];
    std::snprintf(note, sizeof note, "arrival %.4f s (reference %.4f s)", run.arrival, ref.arrival);
    m.note = m.note.empty() ? note : m.note + "; " + note;
    return m;
  });
  rows.insert(rows.end(), measured.begin(), measured.end());
  return rows;
}

// --- The peers' 3D dam break -------------------------------------------------------------------

// examples/dam_break_peer_3d.json (SPlisHSPlasH's DamBreakModel), 1 s. No 3D reference has been
// run, so the row has no error; its note gives the front's arrival at the far wall.
std::vector<Measurement> peer_dam_break_3d(const Options& options) {
  // r0 = 0.05 m: 8000 water particles (the peers' particle radius, 0.025 m); 1/46 m: 46^3 =
  // 97 336, the count SPlisHSPlasH 2.16 DFSPH was timed at here (90 s for 1 s, 2 threads).
  const auto levels = r0_levels(options, {0.05, 1.0 / 46.0}, {0.1});
  // The paper's V_max, at the coarse level only: at 97 336 particles it takes about twice the
  // default's steps (its dt follows the fastest particle).
  const std::vector<Variant> variants = {{"default", {}}, {"cfl_absolute", {"time.cfl_speed=absolute"}, false, 0.04}};
  return sweep("peer_dam_break_3d", options, variants, levels, [&](const Variant& variant, double r0, int threads) {
    Meter meter(threads);
    auto sim = io::make_simulation<3>("dam_break_peer_3d.json",
                                      joined({io::assignment("resolution.r0", r0)}, variant.overrides));
    const double far_wall = 2.0 - 2.0 * r0;
    double arrival = 0.0, last_time = 0.0, last_front = -0.95;
    for (double t = 0.01; t <= 1.0 + 1e-9; t += 0.01) {
      meter.advance(*sim, t);
      const auto& q = sim->particles();
      const double front = postproc::surge_front<3>(q.position.leftCols(q.fluid_count), 0, r0);
      if (arrival == 0.0 && front >= far_wall)
        arrival = last_time + (sim->time() - last_time) * (far_wall - last_front) / std::max(front - last_front, 1e-12);
      last_time = sim->time();
      last_front = front;
    }
    Measurement m;
    m.case_name = "peer_dam_break_3d";
    m.dimension = 3;
    m.level = r0_text(r0);
    meter.finish(m, sim->particles().fluid_count, sim->time());
    m.error_name = "none (no 3D reference run)";
    char note[64];
    std::snprintf(note, sizeof note, "front at the far wall at %.4f s", arrival);
    m.note = note;
    return m;
  });
}

// --- Per-step cost against N ----------------------------------------------------------------

std::vector<Measurement> scaling(const Options& options) {
  // The peers' dam break from rest, r0 halved four times: 3969 to about 1e6 particles.
  const auto levels =
      r0_levels(options, {0.0237, 0.01185, 0.005925, 0.0029625, 0.00148125}, {0.0237, 0.01185});
  // Incomplete-Cholesky CG needs ever more iterations as N grows: not run at 1e6.
  const std::vector<Variant> variants = {{"default", {}, false, 0.0029}, {"amg_pcg", {"pressure.solver=amg_pcg"}}};
  // The scene's domain reaches 12 m for the spray thrown up the far wall: at r0 = 1.48 mm it
  // would hold 2.4e7 particles at spacing r0, above the scene guard's 2e7, though 1e6 are seeded.
  const std::string room_for_1e6 = "resolution.max_particles=3e7";
  return sweep("scaling", options, variants, levels, [&](const Variant& variant, double r0, int threads) {
    // Five steps of the small levels take a fraction of a second, too short to time once: each
    // level is run again from a fresh start until its timed steps add up to 2 s (at most 9
    // runs), and the run of median wall time is kept.
    std::vector<Measurement> runs;
    double timed = 0.0;
    while (runs.empty() || (timed < 2.0 && runs.size() < 9)) {
      auto sim = io::make_simulation<2>(
          "dam_break_peer_2d.json", joined({io::assignment("resolution.r0", r0), room_for_1e6}, variant.overrides));
      omp_set_num_threads(threads);
      for (int s = 0; s < 2; ++s) sim->step(1.0);  // warm-up: first allocations, the initial pressure
      Measurement m;
      m.case_name = "scaling";
      m.level = r0_text(r0);
      Meter meter(threads);
      const double start = sim->time();
      for (int s = 0; s < 5; ++s) meter.step(*sim, 1.0);
      meter.finish(m, sim->particles().fluid_count, sim->time() - start);
      m.error_name = "none (cost per step only)";
      timed += m.wall_seconds;
      runs.push_back(m);
    }
    std::sort(runs.begin(), runs.end(),
              [](const Measurement& a, const Measurement& b) { return a.wall_seconds < b.wall_seconds; });
    Measurement median = runs[runs.size() / 2];
    if (runs.size() > 1) {
      char note[96];
      std::snprintf(note, sizeof note, "median of %zu runs (%.3g to %.3g s)", runs.size(), runs.front().wall_seconds,
                    runs.back().wall_seconds);
      median.note = note;
    }
    return median;
  });
}

// --- Hard cases: the dt reached and the solver iterations -----------------------------------

std::vector<Measurement> hard_cases(const Options& options) {
  std::vector<Variant> variants;
  for (const auto& h : io::hard_cases()) variants.push_back({h.name, h.run_overrides()});
  if (options.smallest) variants.resize(2);
  return sweep("hard_cases", options, variants, std::vector<int>{0}, [&](const Variant& variant, int, int threads) {
    const io::Scene scene = io::load_scene(io::example_path("paper/square_gap50_uhpscc1.json"), variant.overrides);
    auto seeded = io::make_case<2>(scene);
    const auto& setup = seeded.setup;
    Simulation<2> sim(setup.settings, std::move(seeded.particles));
    const postproc::CastingMetrics metrics = postproc::casting_metrics(setup);
    Measurement m;
    m.case_name = "hard_cases";
    m.level = r0_text(setup.settings.r0);
    double smallest_dt = 1e300;
    Meter meter(threads);
    while (sim.time() < setup.settings.end_time - 1e-12) {
      meter.step(sim, setup.settings.end_time - sim.time());
      smallest_dt = std::min(smallest_dt, sim.last_record().dt);
    }
    meter.finish(m, sim.particles().fluid_count, sim.time());
    const auto sample = metrics.sample(sim.particles());
    m.error_name = "none (stability: runs to the end)";
    char note[160];
    std::snprintf(note, sizeof note, "smallest dt %.3g s, mould fill %.3f, leaked %d", smallest_dt,
                  sample.mould_fill_fraction, sample.leaked);
    m.note = note;
    return m;
  });
}

}  // namespace

const std::vector<Case>& cases() {
  static const std::vector<Case> all = {
      {"poiseuille",
       "Bingham plane Poiseuille (examples/poiseuille_bingham_2d.json, xi = 0.25, m = 1000 s) from rest to t = 1 s; "
       "error: relative L2 norm of u - u_ref against the regularised reference (../shared/reference/VALIDATION.md 1b). Explicit "
       "viscosity starts from the implicit steady state and is extrapolated to t = 1 s.",
       poiseuille},
      {"dam_break",
       "Newtonian dam break, column height 2 x width (examples/dam_break_2d.json), 1 s; error: worst relative surge "
       "front error against Martin & Moyce for T <= 3 after the best time shift of at most 0.2.",
       dam_break},
      {"hydrostatic",
       "Hydrostatic tank (examples/hydrostatic_tank_2d.json), H = 0.4 m, to t sqrt(g/H) = 50; errors: floor pressure "
       "against rho g H, and the largest speed seen over sqrt(g H).",
       hydrostatic},
      {"casting",
       "The paper's square-mould filling (examples/paper/square_gap50_uhpscc1.json: UHPSCC1, 2.5 % of 30 mm fibres) "
       "until the mix comes to rest; errors against a reference run at a finer r0 (its row; by default half the finest "
       "level's, 4x its particles): the largest difference in mould fill fraction over time, and the relative "
       "difference in the fibres' <|e_x|> in the mould at the end. Explicit viscosity (the paper's scheme, dt from "
       "eq. 12 with mu = eta + m tau0) runs its first steps and is extrapolated to the reference's filling time.",
       casting},
      {"peer_dam_break",
       "The peers' dam break (examples/dam_break_peer_2d.json: 4 m tank, 1.5 m water column), 1 s; errors against a "
       "reference run at a finer r0 (its row; by default half the finest level's): the time the front reaches the far "
       "wall, and the run-up height at 1 s (the top of the water at the far wall, spray left out). "
       "ic_cg_corrected_every_step (the defaults before session 28) and cholmod take the deferred Laplacian "
       "correction in every step (up to 20 PPE solves a step) and are not run below r0 = 20 mm.",
       peer_dam_break},
      {"peer_dam_break_3d",
       "The peers' 3D dam break (examples/dam_break_peer_3d.json, SPlisHSPlasH's DamBreakModel: a 1 m cube of water in "
       "a 4 x 3 x 1.5 m tank), 1 s, at 8000 and 97 336 water particles; cost only (no 3D reference), the front's "
       "arrival at the far wall in the note.",
       peer_dam_break_3d},
      {"scaling",
       "Cost per step against N: the peers' dam break from rest, 5 steps after 2 warm-up steps, r0 halved from "
       "0.0237 m (3969 particles) to about 1e6 particles.",
       scaling},
      {"hard_cases",
       "The stability cases of tests/validation/test_hard_cases.cpp (the square casting at r0 = 10 mm: m = 1e7 and "
       "1e2, tau0 = 5000 Pa, eta = 1000 and 0.01 Pa s, a 300 mm drop, an outlet 3 r0 wide, fibres at 10 % at "
       "r0 = 5 mm), each to its end: the dt reached and the solver iterations; no error measure.",
       hard_cases},
  };
  return all;
}

}  // namespace fibresph::bench
