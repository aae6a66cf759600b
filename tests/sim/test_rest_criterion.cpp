// The end-of-filling criterion: at rest only after the rms speed has stayed below the threshold
// for the whole duration, with every gate open; any faster step starts the count again.
#include <gtest/gtest.h>

#include "sim/rest_criterion.hpp"

namespace fibresph {
namespace {

TEST(RestCriterion, NeedsTheWholeDurationBelowTheThreshold) {
  RestCriterion rest(0.01, 0.1);
  EXPECT_FALSE(rest.update(0.00, 0.005, false));
  EXPECT_FALSE(rest.update(0.05, 0.005, false));
  EXPECT_FALSE(rest.update(0.08, 0.02, false));  // moving again: the count restarts
  EXPECT_LT(rest.resting_since(), 0.0);
  EXPECT_FALSE(rest.update(0.10, 0.005, false));
  EXPECT_FALSE(rest.update(0.19, 0.005, false));
  EXPECT_TRUE(rest.update(0.20, 0.005, false));
  EXPECT_DOUBLE_EQ(rest.resting_since(), 0.10);
}

TEST(RestCriterion, WaitsForTheGates) {
  RestCriterion rest(0.01, 0.1);
  EXPECT_FALSE(rest.update(0.0, 0.0, true));
  EXPECT_FALSE(rest.update(0.5, 0.0, true));  // a hopper at rest behind a closed gate is not done
  EXPECT_FALSE(rest.update(0.6, 0.0, false));
  EXPECT_TRUE(rest.update(0.7, 0.0, false));
}

TEST(RestCriterion, OffWhenTheSpeedIsZero) {
  RestCriterion rest(0.0, 0.1);
  EXPECT_FALSE(rest.enabled());
  EXPECT_FALSE(rest.update(10.0, 0.0, false));
}

}  // namespace
}  // namespace fibresph
