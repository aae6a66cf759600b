#pragma once
// What the casting case measures of a run (bench/bench_cases): the mould's fill fraction against
// time and the fibres' mean orientation at the end; and the same read back from a finished
// `fibresph run` folder, so that the case's reference (4x the particles of its finest level, hours
// of stepping) can be run once, resumed across sessions with `fibresph resume`, and reused.
#include <cmath>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "measurement.hpp"
#include "io/scene.hpp"
#include "sim/domain.hpp"
#include "sim/particles.hpp"

namespace fibresph::bench {

struct CastingHistory {
  std::vector<double> time, fill;
  double orientation_x = std::nan("");  // <|e_x|> of the fibres whose centre is in the mould
};

// <|e_x|> of the fibres whose centre lies in the 200 x 200 mm mould.
double mould_orientation_x(const ParticleSet<2>& particles, const Domain<2>& domain);

// The history of a finished run of `expected` (the casting's scene at the reference r0) in run
// folder `dir`, and its cost in `row` (wall time and iterations as the run recorded them; threads
// 0: not recorded in a run folder). Throws std::runtime_error naming the file and what is wrong:
// no run folder, another scene, a scene key that differs from `expected` other than the solvers
// (pressure.solver, viscosity.solver), a run that did not finish (stopped or still running).
CastingHistory read_casting_run(const std::filesystem::path& dir, const io::Scene& expected, Measurement& row);

// Waits until the run in folder `dir` has finished (read_casting_run would take it), polling it
// every 5 s and telling `say` its progress every 10 minutes. Throws std::runtime_error naming the
// folder when its metrics.csv has not grown for 10 minutes (the run was stopped or killed).
void wait_for_casting_run(const std::filesystem::path& dir, const io::Scene& expected,
                          const std::function<void(const std::string&)>& say);

}  // namespace fibresph::bench
