// Hydrostatic tank (VALIDATION.md 4), 2D and 3D: bottom pressure within 1 % of rho g H, spurious
// speed <= 1e-3 sqrt(g H) up to t sqrt(g/H) = 50, no particle lost.
#include <gtest/gtest.h>

#include <cmath>

#include "support/scene_runner.hpp"

namespace fibresph {
namespace {

template <int D>
void check_tank(const std::string& example) {
  auto sim = testing::make_simulation<D>(example);
  const double H = 0.4, g = 9.81, rho = 1000.0;
  const double r0 = sim->settings().r0;
  const int fluid = sim->particles().fluid_count;
  const double speed_scale = std::sqrt(g * H);
  const double time_scale = std::sqrt(H / g);
  double worst_speed = 0.0;
  for (int k = 1; k <= 10; ++k) {
    sim->advance(5.0 * k * time_scale);
    const auto& q = sim->particles();
    for (int a = 0; a < q.fluid_count; ++a) worst_speed = std::max(worst_speed, q.velocity.col(a).norm());
  }
  EXPECT_GE(sim->time(), 50.0 * time_scale * (1 - 1e-9));
  const auto& q = sim->particles();
  // Floor pressure: the bottom layer (at r0/2) extrapolated to the floor.
  double bottom = 0.0;
  int count = 0;
  for (int a = 0; a < q.fluid_count; ++a)
    if (q.position(D - 1, a) < r0) {
      bottom += q.pressure[a];
      ++count;
    }
  bottom = bottom / count + rho * g * r0 / 2;
  const double expected = rho * g * H;
  ::testing::Test::RecordProperty("bottom_pressure_error", testing::scientific((bottom - expected) / expected));
  ::testing::Test::RecordProperty("spurious_speed", testing::scientific(worst_speed / speed_scale));
  EXPECT_NEAR(bottom / expected, 1.0, 0.01);
  EXPECT_LE(worst_speed, 1e-3 * speed_scale);
  EXPECT_EQ(q.fluid_count, fluid);
  for (int a = 0; a < q.fluid_count; ++a) ASSERT_TRUE(sim->settings().domain.contains(q.position.col(a)));
  // No interior particle flagged as free surface: one layer (the top) is.
  int surface = 0;
  for (int a = 0; a < q.fluid_count; ++a) {
    if (q.free_surface[a]) {
      ++surface;
      EXPECT_GT(q.position(D - 1, a), H - r0) << "interior particle " << a << " flagged as free surface";
    }
  }
  EXPECT_GT(surface, 0);
}

TEST(HydrostaticTank, StaysAtRest2D) { check_tank<2>("hydrostatic_tank_2d.json"); }
TEST(HydrostaticTank, StaysAtRest3D) { check_tank<3>("hydrostatic_tank_3d.json"); }

}  // namespace
}  // namespace fibresph
