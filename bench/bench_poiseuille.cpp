// First speed-against-error benchmark (not a test): Bingham plane Poiseuille (xi = 0.25,
// m = 1000 s, examples/poiseuille_bingham_2d.json) at three resolutions, implicit and explicit
// viscosity side by side. Prints a table and writes it as CSV.
//
// Explicit viscosity needs dt <= alpha2 r0^2 rho / (eta + m tau0) (paper eq. 12), about 1e-8 s here,
// i.e. ~1e8 steps to reach the steady state at t = 1 s. So the explicit run starts from the
// implicit steady state, takes `explicit_steps` steps (its steady state is that of the same
// spatial operator, which those steps confirm), and its wall time to t = 1 s is extrapolated from
// the measured cost per step; the table says so.
#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "postproc/poiseuille_reference.hpp"
#include "support/poiseuille_channel.hpp"
#include "support/scene_runner.hpp"

using namespace fibresph;

namespace {

struct Row {
  std::string scheme;
  int particles = 0;
  long steps = 0;
  double mean_dt = 0, wall = 0, rate = 0, l2 = 0;
  bool extrapolated = false;
};

double l2_error(const ParticleSet<2>& q, const postproc::BinghamPoiseuille& ref) {
  double num = 0, den = 0;
  for (int a = 0; a < q.fluid_count; ++a) {
    const double u = ref.velocity(q.position(1, a));
    num += std::pow(q.velocity(0, a) - u, 2);
    den += u * u;
  }
  return std::sqrt(num / den);
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> levels = {20, 40, 80};
  long explicit_steps = 2000;
  std::string csv = "bench_poiseuille.csv";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--smallest") levels = {20};
    if (a == "--explicit-steps" && i + 1 < argc) explicit_steps = std::stol(argv[++i]);
    if (a == "--csv" && i + 1 < argc) csv = argv[++i];
  }
  const double end = 1.0;
  std::vector<Row> rows;
  for (int across : levels) {
    const testing::PoiseuilleChannel channel{across, 0.25, testing::PoiseuilleChannel::tau0};
    const postproc::BinghamPoiseuille ref(channel.body_force(), channel.H, channel.eta, channel.tau0, channel.m);

    auto implicit = testing::make_simulation<2>("poiseuille_bingham_2d.json", channel.overrides());
    auto t0 = std::chrono::steady_clock::now();
    implicit->advance(end);
    Row imp{"implicit", implicit->particles().size(), implicit->step_count()};
    imp.wall = seconds_since(t0);
    imp.mean_dt = end / imp.steps;
    imp.rate = imp.particles * imp.steps / imp.wall;
    imp.l2 = l2_error(implicit->particles(), ref);
    rows.push_back(imp);

    auto overrides = channel.overrides();
    overrides.push_back("viscosity.scheme=explicit");
    auto expl = testing::make_simulation<2>("poiseuille_bingham_2d.json", overrides);
    expl->particles().position = implicit->particles().position;
    expl->particles().velocity = implicit->particles().velocity;
    t0 = std::chrono::steady_clock::now();
    for (long s = 0; s < explicit_steps; ++s) expl->step(end);
    const double wall = seconds_since(t0);
    Row ex{"explicit", expl->particles().size(), static_cast<long>(std::ceil(end / (expl->time() / explicit_steps)))};
    ex.mean_dt = expl->time() / explicit_steps;
    ex.wall = wall / explicit_steps * ex.steps;
    ex.rate = ex.particles * explicit_steps / wall;
    ex.l2 = l2_error(expl->particles(), ref);
    ex.extrapolated = true;
    rows.push_back(ex);
  }

  std::printf("Bingham plane Poiseuille, xi = 0.25, m = 1000 s, to t = %.1f s, %d thread(s)\n", end, omp_get_max_threads());
  std::printf("%-9s %9s %12s %10s %12s %16s %9s\n", "scheme", "particles", "steps", "mean dt", "wall s", "particle-steps/s",
              "L2 error");
  std::ofstream out(csv);
  out << "scheme,particles,steps,mean_dt,wall_seconds,particle_steps_per_second,l2_error,extrapolated\n";
  for (const auto& r : rows) {
    std::printf("%-9s %9d %12ld %10.3g %11.4g%s %16.3g %8.3f%%\n", r.scheme.c_str(), r.particles, r.steps, r.mean_dt,
                r.wall, r.extrapolated ? "*" : " ", r.rate, 100 * r.l2);
    out << r.scheme << ',' << r.particles << ',' << r.steps << ',' << r.mean_dt << ',' << r.wall << ',' << r.rate << ','
        << r.l2 << ',' << (r.extrapolated ? 1 : 0) << '\n';
  }
  std::printf("* explicit: %ld steps measured from the implicit steady state, wall time extrapolated to t = %.1f s\n",
              explicit_steps, end);
  return 0;
}
