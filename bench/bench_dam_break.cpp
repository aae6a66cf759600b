// Speed against error for the peers' 2D dam break (examples/dam_break_peer_2d.json: a 1.5 m
// water column in a 4 m x 4 m tank, 1 s): resolutions a factor 2 apart in r0 and PPE solvers
// side by side, at the thread count OpenMP is given. Prints a table and writes CSV.
//
// Error measures, against the finest run of the same solver (the reference; issue 6 wants 4x the
// particles of the case measured, so the finest level is run only as the reference):
//  - t_wall: the time the surge front reaches the far wall (x = 4 m - 2 r0);
//  - run-up: the height of the highest water particle within 0.1 m of the far wall at t = 1 s.
#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "postproc/surge_front.hpp"
#include "support/scene_runner.hpp"

using namespace fibresph;

namespace {

struct Row {
  std::string solver;
  double r0 = 0;
  int particles = 0;
  long steps = 0;
  double mean_dt = 0, wall = 0, rate = 0, ppe_per_step = 0, arrival = 0, run_up = 0;
};

Row run(const std::string& solver, double r0) {
  auto sim = testing::make_simulation<2>("dam_break_peer_2d.json",
                                         {"resolution.r0=" + std::to_string(r0), "pressure.solver=" + solver});
  Row row{solver, r0, sim->particles().fluid_count};
  long ppe = 0;
  const auto t0 = std::chrono::steady_clock::now();
  const double far_wall = 4.0 - 2.0 * r0;
  for (double t = 0.01; t <= 1.0 + 1e-9; t += 0.01) {
    while (sim->time() < t - 1e-12) {
      sim->step(t - sim->time());
      ppe += sim->last_record().ppe_iterations;
    }
    const auto& q = sim->particles();
    if (row.arrival == 0.0 && postproc::surge_front<2>(q.position.leftCols(q.fluid_count), 0, r0) >= far_wall)
      row.arrival = sim->time();
  }
  row.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto& q = sim->particles();
  for (int a = 0; a < q.fluid_count; ++a)
    if (q.position(0, a) > 3.9) row.run_up = std::max(row.run_up, q.position(1, a));
  row.steps = sim->step_count();
  row.mean_dt = sim->time() / row.steps;
  row.rate = row.particles * static_cast<double>(row.steps) / row.wall;
  row.ppe_per_step = static_cast<double>(ppe) / row.steps;
  return row;
}

std::vector<std::string> split(const std::string& list) {
  std::vector<std::string> items;
  for (std::size_t start = 0, comma; start <= list.size(); start = comma + 1) {
    comma = list.find(',', start);
    if (comma == std::string::npos) comma = list.size();
    items.push_back(list.substr(start, comma - start));
  }
  return items;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<double> levels = {0.0474, 0.0237, 0.01185};
  std::vector<std::string> solvers = {"cg_ichol", "cholmod", "amg_pcg"};
  std::string csv = "bench_dam_break.csv";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--smallest") levels = {0.0948, 0.0474};
    if (a == "--solvers" && i + 1 < argc) solvers = split(argv[++i]);
    if (a == "--levels" && i + 1 < argc) {
      levels.clear();
      for (const auto& item : split(argv[++i])) levels.push_back(std::stod(item));
    }
    if (a == "--csv" && i + 1 < argc) csv = argv[++i];
  }
  std::printf("2D dam break, 1.5 m column in a 4 m tank, 1 s, %d thread(s); error against the finest r0\n",
              omp_get_max_threads());
  std::printf("%-9s %8s %9s %7s %10s %9s %14s %8s %9s %8s %9s %8s\n", "solver", "r0", "particles", "steps", "mean dt",
              "wall s", "particle-st/s", "PPE it", "t_wall s", "err", "run-up m", "err");
  std::ofstream out(csv);
  out << "solver,r0,particles,steps,mean_dt,wall_seconds,particle_steps_per_second,ppe_iterations_per_step,"
         "threads,front_arrival,front_arrival_error,run_up,run_up_error\n";
  for (const auto& solver : solvers) {
    std::vector<Row> rows;
    for (double r0 : levels) rows.push_back(run(solver, r0));
    const Row& ref = rows.back();
    for (const auto& r : rows) {
      const double e_arrival = std::abs(r.arrival - ref.arrival) / ref.arrival;
      const double e_run_up = ref.run_up > 0 ? std::abs(r.run_up - ref.run_up) / ref.run_up : 0.0;
      std::printf("%-9s %8.5f %9d %7ld %10.3g %9.2f %14.3g %8.1f %9.4f %7.2f%% %9.3f %7.2f%%%s\n", r.solver.c_str(),
                  r.r0, r.particles, r.steps, r.mean_dt, r.wall, r.rate, r.ppe_per_step, r.arrival, 100 * e_arrival,
                  r.run_up, 100 * e_run_up, &r == &ref ? "  (reference)" : "");
      out << r.solver << ',' << r.r0 << ',' << r.particles << ',' << r.steps << ',' << r.mean_dt << ',' << r.wall << ','
          << r.rate << ',' << r.ppe_per_step << ',' << omp_get_max_threads() << ',' << r.arrival << ',' << e_arrival
          << ',' << r.run_up << ',' << e_run_up << '\n';
    }
  }
  return 0;
}
