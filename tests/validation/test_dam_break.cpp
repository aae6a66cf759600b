// Newtonian dam break, column height 2 x width (examples/dam_break_2d.json), against Martin & Moyce
// (1952) as tabulated in ../shared/reference/VALIDATION.md 3: the surge front Z = x/a within 10 % for T <= 3 after a
// constant time shift of at most 0.2, T = t sqrt(2 g / a).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "postproc/surge_front.hpp"
#include "support/scene_runner.hpp"

namespace fibresph {
namespace {

TEST(DamBreak, FrontFollowsMartinAndMoyce) {
  auto sim = testing::make_simulation<2>("dam_break_2d.json");
  const double a = 0.1, g = 9.81;
  const double time_scale = std::sqrt(2 * g / a);
  std::vector<double> T, Z;
  for (double t = 0.0; t <= 0.235; t += 0.0025) {
    sim->advance(t);
    const auto& q = sim->particles();
    T.push_back(sim->time() * time_scale);
    Z.push_back(postproc::surge_front<2>(q.position.leftCols(q.fluid_count), 0, sim->settings().r0) / a);
  }
  const auto& table = postproc::martin_moyce_front();
  double best_error = 1e9, best_shift = 0.0;
  for (double shift = -0.2; shift <= 0.2 + 1e-12; shift += 0.01) {
    double worst = 0.0;
    for (const auto& [t_ref, z_ref] : table) {
      if (t_ref > 3.0 || t_ref + shift < 0.0) continue;
      worst = std::max(worst, std::abs(postproc::interpolate(T, Z, t_ref + shift) - z_ref) / z_ref);
    }
    if (worst < best_error) {
      best_error = worst;
      best_shift = shift;
    }
  }
  RecordProperty("front_error", testing::scientific(best_error));
  RecordProperty("time_shift", testing::scientific(best_shift));
  EXPECT_LE(best_error, 0.10) << "best shift " << best_shift;
}

// Past the impact on the far wall (T = 3.8), the run-up and its fall back to t = 1 s (T = 14):
// the violent part of the flow, where the kernel-corrected pressure gradient blew up at 0.21-0.34 s
// (docs/validation.md). Nothing may trip a guard, and the mechanical energy (kinetic plus
// potential above the floor) may only fall: an unstable scheme feeds energy in. It must also
// have fallen clearly by 1 s: the impact and the breaking run-up dissipate.
TEST(DamBreak, RunsThroughTheImpactAndRunUpToOneSecondLosingEnergy) {
  auto sim = testing::make_simulation<2>("dam_break_2d.json", {"time.end=1", "output.interval=0.05"});
  const double g = 9.81;
  auto energy = [&] {
    const auto& q = sim->particles();
    double e = 0.0;
    for (int a = 0; a < q.fluid_count; ++a)
      e += q.mass[a] * (0.5 * q.velocity.col(a).squaredNorm() + g * q.position(1, a));
    return e;
  };
  const double start = energy();
  double highest = start;
  for (double t = 0.01; t <= 1.0 + 1e-9; t += 0.01) {
    ASSERT_NO_THROW(sim->advance(t)) << "at t = " << t;
    highest = std::max(highest, energy());
  }
  EXPECT_NEAR(sim->time(), 1.0, 1e-9);
  const double end = energy();
  RecordProperty("energy_peak_over_start", testing::scientific(highest / start));
  RecordProperty("energy_end_over_start", testing::scientific(end / start));
  std::printf("dam break to 1 s: peak energy %.4f, final %.4f of the initial\n", highest / start, end / start);
  EXPECT_LE(highest, 1.005 * start);
  EXPECT_LT(end, 0.8 * start);
}

// The PPE's tolerance follows the flow (sim/stepper.cpp choose_pressure_tolerance): a calm step
// (rms speed below pressure.calm_speed) solves to pressure.tolerance, where the residual is the
// spurious current of a mix at rest, a step in flow to pressure.flow_tolerance. The column at
// release is calm, then falls; the same run with the flow tolerance as tight as the calm one
// must take more iterations in flow, and both must meet the tolerance of each step.
TEST(DamBreak, ThePpeSolvesToTheCalmToleranceAtRestAndTheFlowToleranceInFlow) {
  struct Solves {
    int calm = 0, flowing = 0;
    long flow_iterations = 0;
    double worst_calm = 0.0, worst_flowing = 0.0;
  };
  const auto run = [](const std::string& flow_tolerance) {
    auto sim = testing::make_simulation<2>("dam_break_2d.json", {"pressure.flow_tolerance=" + flow_tolerance});
    const double calm_speed = sim->settings().calm_speed;
    Solves solves;
    double rms = 0.0;  // at the start of each step: what the stepper decides by
    for (int k = 0; k < 60; ++k) {
      sim->step(1.0);
      const StepRecord& r = sim->last_record();
      if (rms < calm_speed) {
        ++solves.calm;
        solves.worst_calm = std::max(solves.worst_calm, r.ppe_residual);
      } else {
        ++solves.flowing;
        solves.flow_iterations += r.ppe_iterations;
        solves.worst_flowing = std::max(solves.worst_flowing, r.ppe_residual);
      }
      rms = r.rms_speed;
    }
    return solves;
  };
  const Solves loose = run("1e-5"), tight = run("1e-8");
  ASSERT_GT(loose.calm, 0);
  ASSERT_GT(loose.flowing, 20);
  EXPECT_LE(loose.worst_calm, 1e-7);  // pressure.tolerance 1e-8, and hypre's 10x allowance
  EXPECT_LE(tight.worst_flowing, 1e-7);
  EXPECT_LE(loose.worst_flowing, 1e-4);
  EXPECT_GT(loose.worst_flowing, 1e-7) << "the flow's solves met the calm tolerance: the switch did nothing";
  EXPECT_LT(loose.flow_iterations, tight.flow_iterations);
  // A tank at rest is calm in every step: its solves meet the calm tolerance, which they would
  // not at the flow's (the check can fail).
  const auto worst_at_rest = [](const std::vector<std::string>& overrides) {
    auto sim = testing::make_simulation<2>("hydrostatic_tank_2d.json", overrides);  // the plain scheme: each step solves for the whole pressure
    double worst = 0.0;
    for (int k = 0; k < 20; ++k) {
      sim->step(1.0);
      worst = std::max(worst, sim->last_record().ppe_residual);
    }
    return worst;
  };
  EXPECT_LE(worst_at_rest({"pressure.scheme=plain"}), 1e-7);
  EXPECT_GT(worst_at_rest({"pressure.scheme=plain", "pressure.tolerance=1e-5"}), 1e-7);
}

}  // namespace
}  // namespace fibresph
