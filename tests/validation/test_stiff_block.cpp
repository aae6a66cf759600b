// Stiff regularisation (m = 1e5 and 1e7 s) with implicit viscosity: a Bingham block whose yield
// stress (2 kPa) exceeds what its weight can overcome (rho g H = 1.2 kPa) stays at rest for 1 s.
#include <gtest/gtest.h>

#include <cmath>

#include "support/scene_runner.hpp"

namespace fibresph {
namespace {

class StiffBlock : public ::testing::TestWithParam<double> {};

TEST_P(StiffBlock, StaysAtRest) {
  auto sim = testing::make_simulation<2>("bingham_block_2d.json", {"material.m=" + std::to_string(GetParam())});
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

INSTANTIATE_TEST_SUITE_P(Regularisation, StiffBlock, ::testing::Values(1e5, 1e7),
                         [](const auto& info) { return info.param > 1e6 ? std::string("m1e7") : std::string("m1e5"); });

}  // namespace
}  // namespace fibresph
