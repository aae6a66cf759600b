// The free-surface flags (sim/free_surface.hpp): the plain threshold from all-interior flags, and the
// hysteresis band that keeps a surface particle on the surface until div r clears it.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "sim/free_surface.hpp"

namespace fibresph {
namespace {

TEST(FreeSurface, EntersBelowTheThresholdAndLeavesAboveTheBand) {
  const double threshold = 1.5, band = 0.05;
  Eigen::VectorXd div_r(6);
  div_r << 1.2, 1.499, 1.5, 1.53, 1.56, 2.0;
  std::vector<std::uint8_t> flags(6, interior_particle);
  // From all-interior flags (the first step): the plain threshold.
  EXPECT_EQ(mark_free_surface(div_r, 6, threshold, band, flags), 2);
  EXPECT_EQ(flags, (std::vector<std::uint8_t>{1, 1, 0, 0, 0, 0}));
  // Every particle on the surface before (an enclosed pocket's flag counts too): inside the band it stays.
  flags = {1, 1, 1, 2, 1, 1};
  EXPECT_EQ(mark_free_surface(div_r, 6, threshold, band, flags), 4);
  EXPECT_EQ(flags, (std::vector<std::uint8_t>{1, 1, 1, 1, 0, 0}));
  // Marking again from the result changes nothing (a frame's refresh after the step's own marking).
  auto again = flags;
  mark_free_surface(div_r, 6, threshold, band, again);
  EXPECT_EQ(again, flags);
  // No band: the plain threshold whatever the flags were.
  flags = {1, 1, 1, 1, 1, 1};
  EXPECT_EQ(mark_free_surface(div_r, 6, threshold, 0.0, flags), 2);
}

TEST(FreeSurface, AParticleCreepingAcrossTheThresholdFlipsOnceNotEveryStep) {
  // div r oscillating by 1e-4 about the threshold, as a particle of a mix at rest creeps.
  const double threshold = 1.5;
  auto flips = [&](double band) {
    std::vector<std::uint8_t> flag(1, interior_particle);
    int count = 0;
    for (int step = 0; step < 100; ++step) {
      Eigen::VectorXd div_r(1);
      div_r << threshold + (step % 2 ? 1e-4 : -1e-4);
      const auto before = flag[0];
      mark_free_surface(div_r, 1, threshold, band, flag);
      count += flag[0] != before;
    }
    return count;
  };
  EXPECT_EQ(flips(0.0), 100);
  EXPECT_EQ(flips(0.05), 1);
}

}  // namespace
}  // namespace fibresph
