// Stiff regularisation (m = 1e5 and 1e7 s) with implicit viscosity: a Bingham block whose yield
// stress (2 kPa) exceeds what its weight can overcome (rho g H = 1.2 kPa) stays at rest for 1 s.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "support/scene_runner.hpp"

namespace fibresph {
namespace {

class StiffBlock : public ::testing::TestWithParam<double> {};

TEST_P(StiffBlock, StaysAtRest) {
  auto sim = testing::make_simulation<2>("bingham_block_2d.json", {io::assignment("material.m", GetParam())});
  const double H = 0.05, g = 9.81;
  const auto start = sim->particles().position;
  double worst_speed = 0.0;
  for (int k = 1; k <= 10; ++k) {
    ASSERT_NO_THROW(sim->advance(0.1 * k));
    const auto& q = sim->particles();
    for (int a = 0; a < q.fluid_count; ++a) worst_speed = std::max(worst_speed, q.velocity.col(a).norm());
  }
  const auto& q = sim->particles();
  const double drift = (q.position.leftCols(q.fluid_count) - start.leftCols(q.fluid_count)).colwise().norm().maxCoeff();
  RecordProperty("max_speed", testing::scientific(worst_speed));
  RecordProperty("max_displacement_over_r0", testing::scientific(drift / sim->settings().r0));
  EXPECT_LE(worst_speed, 1e-4 * std::sqrt(g * H));
  EXPECT_LE(drift, 0.01 * sim->settings().r0);
}

// The same block with a yield stress its weight overcomes (tau0 = 200 Pa < rho g H = 1.2 kPa)
// slumps and spreads; with time.rest_speed the run ends once it has settled, well before
// time.end. It runs with the default scheme of a yield-stress mix (the arrest scheme) and the
// issue's criterion, 1 mm/s; with the paper's plain scheme the settled heap keeps creeping at an
// rms speed of 5-6 mm/s and never meets it (docs/validation.md, "Arrest and volume").
TEST(SlumpingBlock, ComesToRestAndTheRunEndsThere) {
  constexpr double rest_speed = 1e-3, rest_duration = 0.1, end = 5.0;
  auto sim = testing::make_simulation<2>(
      "bingham_block_2d.json", {"material.tau0=200", "resolution.r0=0.005", io::assignment("time.end", end),
                                // a floor wide enough that the heap never reaches its side walls
                                "walls.0.min=[-0.2,0]", "walls.0.max=[0.4,0.1]", "domain.min=[-0.25,-0.05]",
                                "domain.max=[0.45,0.15]",
                                io::assignment("time.rest_speed", rest_speed),
                                io::assignment("time.rest_duration", rest_duration)});
  struct Watch : SimulationObserver<2> {
    double top_speed = 0.0, last_rms = 0.0, slow_since = 0.0;
    void on_step(const ParticleSet<2>&, const StepRecord& r) override {
      top_speed = std::max(top_speed, r.rms_speed);
      if (r.rms_speed >= rest_speed) slow_since = r.time;
      last_rms = r.rms_speed;
    }
  } watch;
  const auto& q = sim->particles();
  auto width = [&] {
    double lo = 1e9, hi = -1e9;
    for (int a = 0; a < q.fluid_count; ++a) lo = std::min(lo, q.position(0, a)), hi = std::max(hi, q.position(0, a));
    return hi - lo;
  };
  const double width0 = width();
  const int count = q.fluid_count;
  sim->run(watch);
  RecordProperty("rest_time", testing::scientific(sim->came_to_rest_at()));
  RecordProperty("spread", testing::scientific(width() / width0));
  EXPECT_GT(watch.top_speed, 5 * rest_speed);              // it did flow
  EXPECT_GT(width(), 1.2 * width0);                          // and spread
  ASSERT_GT(sim->came_to_rest_at(), 0.0);                    // then the criterion fired
  EXPECT_LT(sim->time(), end);                               // and ended the run early
  EXPECT_NEAR(sim->time() - sim->came_to_rest_at(), rest_duration, 0.01);
  EXPECT_NEAR(sim->came_to_rest_at(), watch.slow_since, 0.01);
  EXPECT_LT(watch.last_rms, rest_speed);
  EXPECT_EQ(q.fluid_count, count);
}

// Issue 23: a block that is statically stable near its limit, rho g H / tau0 = 1.97 (tau0 =
// 600 Pa, so well below rho g H = 1.2 kPa; a vertical face of a Bingham body stands up to between
// 2 and 3.8 tau0 / (rho g), the lower and upper bounds of plasticity), with the arrest scheme
// (tests/support/scene_runner.hpp) at r0 = 2.5 mm: it stays put, drifting less than 0.01 r0 in
// 1 s. Nearly all of the drift is the start, where the carried pressure goes from the inviscid
// first projection's to the block's equilibrium: its displacement goes as dt^2 (0.0138, 0.0042 and
// 0.0010 r0 at dt = 1.8, 1.0 and 0.5 ms), so the first steps are short (sim/time_step.hpp
// start_up_scale): 0.0072 r0 (docs/validation.md, "The block's start"). After the start it creeps
// at the regularised law's rate, 4.6e-7 m/s.
TEST(BlockNearItsYieldLimit, StaysPutWithTheArrestScheme) {
  auto overrides = testing::arrest_scheme();
  overrides.push_back("material.tau0=600");
  auto sim = testing::make_simulation<2>("bingham_block_2d.json", overrides);
  const auto start = sim->particles().position;
  const auto& q = sim->particles();
  auto drift = [&] {
    return (q.position.leftCols(q.fluid_count) - start.leftCols(q.fluid_count)).colwise().norm().maxCoeff();
  };
  sim->advance(0.1);
  const double after_start = drift();
  sim->advance(1.0);
  const double r0 = sim->settings().r0;
  const double speed = q.velocity.leftCols(q.fluid_count).colwise().norm().maxCoeff();
  RecordProperty("drift_over_r0", testing::scientific(drift() / r0));
  RecordProperty("drift_after_0_1_s_over_r0", testing::scientific(after_start / r0));
  RecordProperty("max_speed_at_1_s", testing::scientific(speed));
  EXPECT_LT(drift(), 0.01 * r0);
  EXPECT_LT(speed, 1e-5);
}

INSTANTIATE_TEST_SUITE_P(Regularisation, StiffBlock, ::testing::Values(1e5, 1e7),
                         [](const auto& info) { return info.param > 1e6 ? std::string("m1e7") : std::string("m1e5"); });

}  // namespace
}  // namespace fibresph
