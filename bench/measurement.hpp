#pragma once
// One row of the speed-against-error report (issue 6): what a run cost and how far it is from the
// case's reference. Filled by the cases (bench/bench_cases), printed, written as CSV and Markdown,
// and plotted (bench/bench_report).
#include <cmath>
#include <string>

namespace fibresph::bench {

struct Measurement {
  std::string case_name;  // poiseuille, dam_break, hydrostatic, casting, peer_dam_break
  int dimension = 2;
  std::string variant;    // a named set of scene overrides
  std::string level;      // the resolution, as the case states it ("r0 = 5 mm", "40 across")
  int particles = 0;      // fluid particles (fibre ends included)
  long steps = 0;
  double simulated = 0.0;  // simulated time the wall time is for [s]
  double mean_dt = 0.0;
  double wall_seconds = 0.0;
  double particle_steps_per_second = 0.0;
  double ppe_iterations_per_step = 0.0;
  double viscous_iterations_per_step = 0.0;
  // Resident-set high-water mark of the bench process at the end of the run. The runs of a sweep
  // share the process and the allocator keeps what an earlier, larger run took, so only the
  // largest run of a sweep is measured exactly (the mark is reset before each run, which lowers
  // it to what the process holds, not to zero).
  double peak_memory_mb = 0.0;
  int threads = 1;
  std::string error_name;        // the case's error measure, e.g. "L2 velocity"
  double error = std::nan("");   // relative, against the reference; NaN where not measured
  std::string error2_name;       // a second measure where the case has one
  double error2 = std::nan("");
  bool extrapolated = false;     // wall time and steps extrapolated from a short run (explicit viscosity)
  bool reference = false;        // the reference run itself
  std::string note;
  // Where a step's wall time went (sim/step_phases.hpp), in per cent of the steps' total, largest
  // first: "neighbours 12 %, PPE solve 35 %, ...". Empty for a saved reference.
  std::string profile;
};

}  // namespace fibresph::bench
