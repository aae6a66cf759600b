// Newtonian dam break, column height 2 x width (examples/dam_break_2d.json), against Martin & Moyce
// (1952) as tabulated in VALIDATION.md 3: the surge front Z = x/a within 10 % for T <= 3 after a
// constant time shift of at most 0.2, T = t sqrt(2 g / a).
#include <gtest/gtest.h>

#include <cmath>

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

}  // namespace
}  // namespace fibresph
