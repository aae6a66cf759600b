// The time step's limits (sim/time_step.hpp, paper eq. 12 and the body-force and pressure-wave
// bounds), each against its formula, the smallest one taken; and the steps to the next stop are
// equal (landing_step): dt never jumps at a frame.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/time_step.hpp"

namespace fibresph {
namespace {

SimulationSettings<2> settings() {
  SimulationSettings<2> s;
  s.r0 = 0.01;
  s.h_over_r0 = 1.3;
  s.density = 2000.0;
  s.gravity = Vec<2>(0.0, -9.81);
  s.alpha1 = 0.2;
  s.alpha2 = 0.125;
  s.force_coefficient = 0.25;
  s.pressure_coefficient = 0.5;
  s.viscosity_scheme = ViscosityScheme::automatic;
  return s;
}

TEST(TimeStep, EachLimitIsItsFormula) {
  const auto s = settings();
  const double speed = 2.0, mu = 50.0, p = 4000.0, h = 0.013;
  const auto limits = time_step(s, speed, mu, p);
  EXPECT_DOUBLE_EQ(limits.cfl, 0.2 * 0.01 / 2.0);                             // alpha1 r0 / V_max
  EXPECT_DOUBLE_EQ(limits.viscous, 0.125 * 0.01 * 0.01 * 2000.0 / 50.0);      // alpha2 r0^2 rho / mu
  EXPECT_DOUBLE_EQ(limits.force, 0.25 * std::sqrt(h / 9.81));                 // c sqrt(h / |g|)
  EXPECT_DOUBLE_EQ(limits.pressure, 0.5 * h / std::sqrt(2.0 * p / 2000.0));  // c_p h / sqrt(2 p / rho)
  EXPECT_DOUBLE_EQ(limits.dt, std::min({limits.cfl, limits.force, limits.pressure}));
  EXPECT_EQ(limits.reach, std::numeric_limits<double>::infinity());  // no fastest speed given
  // automatic: explicit viscosity only where its own limit does not bind. Here it would (5e-4 s
  // against the CFL's 1e-3 s), so the step stays at 1e-3 s and the viscous term goes implicit;
  // a thin mix (mu = 1 Pa s: 2.5e-2 s) is explicit.
  EXPECT_DOUBLE_EQ(limits.dt, 1e-3);
  EXPECT_FALSE(limits.explicit_viscosity);
  EXPECT_TRUE(time_step(s, speed, 1.0, p).explicit_viscosity);
}

TEST(TimeStep, TheReachBoundHoldsEveryParticle) {
  auto s = settings();
  s.reach_coefficient = 1.0;
  // Relative speeds of 2 m/s, the fastest particle at 8 m/s: its reach bound is 1.0 r0 / 8,
  // looser than the CFL's 0.2 r0 / 2, which is taken.
  auto limits = time_step(s, 2.0, 0.0, 0.0, 8.0);
  EXPECT_DOUBLE_EQ(limits.reach, 1.0 * 0.01 / 8.0);
  EXPECT_DOUBLE_EQ(limits.dt, 0.2 * 0.01 / 2.0);
  // A particle at 40 m/s binds.
  EXPECT_DOUBLE_EQ(time_step(s, 2.0, 0.0, 0.0, 40.0).dt, 1.0 * 0.01 / 40.0);
  // reach_coefficient = alpha1 with every particle's own speed is the paper's CFL on all.
  s.reach_coefficient = s.alpha1;
  EXPECT_DOUBLE_EQ(time_step(s, 2.0, 0.0, 0.0, 8.0).dt, time_step(s, 8.0, 0.0, 0.0).dt);
}

TEST(TimeStep, TheSmallestLimitIsTakenAndTheSchemesChooseTheViscousOne) {
  auto s = settings();
  // At rest, no pressure: the body force alone.
  EXPECT_DOUBLE_EQ(time_step(s, 0.0, 50.0, 0.0).dt, 0.25 * std::sqrt(0.013 / 9.81));
  // Fast flow: the CFL limit.
  EXPECT_DOUBLE_EQ(time_step(s, 100.0, 50.0, 0.0).dt, 0.2 * 0.01 / 100.0);
  // dt_max caps; nothing moving and no gravity falls back to the output interval.
  s.max_dt = 1e-3;
  EXPECT_DOUBLE_EQ(time_step(s, 0.0, 50.0, 0.0).dt, 1e-3);
  s.max_dt = 0.0;
  s.gravity.setZero();
  s.output_interval = 0.02;
  EXPECT_DOUBLE_EQ(time_step(s, 0.0, 0.0, 0.0).dt, 0.02);
  // A stiff mix: the explicit scheme takes the viscous limit, the implicit one ignores it, and
  // automatic goes implicit.
  s = settings();
  const double mu = 1e6, viscous = 0.125 * 0.01 * 0.01 * 2000.0 / mu;
  s.viscosity_scheme = ViscosityScheme::explicit_;
  EXPECT_DOUBLE_EQ(time_step(s, 0.0, mu, 0.0).dt, viscous);
  EXPECT_TRUE(time_step(s, 0.0, mu, 0.0).explicit_viscosity);
  s.viscosity_scheme = ViscosityScheme::implicit;
  EXPECT_GT(time_step(s, 0.0, mu, 0.0).dt, viscous);
  EXPECT_FALSE(time_step(s, 0.0, mu, 0.0).explicit_viscosity);
  s.viscosity_scheme = ViscosityScheme::automatic;
  EXPECT_GT(time_step(s, 0.0, mu, 0.0).dt, viscous);
  EXPECT_FALSE(time_step(s, 0.0, mu, 0.0).explicit_viscosity);
  // A fixed step is taken as it is.
  s.fixed_dt = 5e-4;
  EXPECT_DOUBLE_EQ(time_step(s, 100.0, mu, 4000.0).dt, 5e-4);
}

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
