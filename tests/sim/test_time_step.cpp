// The steps to the next stop are equal (sim/time_step.hpp landing_step): dt never jumps at a frame.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "sim/time_step.hpp"

namespace fibresph {
namespace {

TEST(LandingStep, SplitsTheRemainingTimeIntoEqualStepsWithinTheLimit) {
  // 0.05 s to the frame at a limit of 3.64e-3 s: 14 steps of 0.05 / 14, not 13 full ones and a
  // short one, and the same dt at every step towards the frame.
  double t = 0.0, first = 0.0;
  int steps = 0;
  while (t < 0.05 * (1.0 - 1e-12)) {
    const double dt = landing_step(3.64e-3, 0.05 - t);
    if (steps == 0) first = dt;
    EXPECT_LE(dt, 3.64e-3);
    EXPECT_NEAR(dt, first, 1e-15);
    t += dt;
    ++steps;
  }
  EXPECT_EQ(steps, 14);
  EXPECT_NEAR(first, 0.05 / 14, 1e-15);
  EXPECT_NEAR(t, 0.05, 1e-15);
}

TEST(LandingStep, TakesTheLimitOrTheRemainderWhereNoSplitIsNeeded) {
  EXPECT_EQ(landing_step(1e-3, std::numeric_limits<double>::infinity()), 1e-3);
  EXPECT_EQ(landing_step(1e-3, 4e-4), 4e-4);   // the last step to the stop
  EXPECT_EQ(landing_step(1e-3, 1e-3), 1e-3);
  EXPECT_NEAR(landing_step(1e-3, 0.1), 1e-3, 1e-18);  // a whole number of full steps stays full
  EXPECT_NEAR(landing_step(1e-3, 1.5e-3), 7.5e-4, 1e-18);
}

}  // namespace
}  // namespace fibresph
