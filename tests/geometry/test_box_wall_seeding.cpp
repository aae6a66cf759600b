// Box walls seeded on a lattice (geometry/seeding.cpp): the wall layer must be closed whatever
// the box's length in units of r0. Before session 10 a 4 m tank at r0 = 23.7 mm (168.8 r0) had a
// gap of 1.77 r0 in its floor at the far corner, and a fluid particle sank through it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "geometry/seeding.hpp"

namespace fibresph::geometry {
namespace {

// The largest gap between neighbouring particles of the first wall layer under the floor (the
// row of boundary particles r0 / 2 below y = 0), across the whole floor and its corners.
double widest_floor_gap(double length, double r0) {
  SeedingInput<2> in;
  in.r0 = r0;
  in.layers = 3;
  BoxWall<2> tank;
  tank.name = "tank";
  tank.lower << 0.0, 0.0;
  tank.upper << length, 1.0;
  tank.closed = {true, true, true, false};
  in.walls.push_back(tank);
  in.fluid.push_back({Vec<2>(0.0, 0.0), Vec<2>(0.5, 0.5)});
  const ParticleSet<2> p = seed_particles(in);
  std::vector<double> xs;
  for (int b = p.fluid_count; b < p.size(); ++b)
    if (std::abs(p.position(1, b) + 0.5 * r0) < 1e-9) xs.push_back(p.position(0, b));
  std::sort(xs.begin(), xs.end());
  EXPECT_GE(xs.size(), 3u);
  double widest = 0.0;
  for (std::size_t i = 1; i < xs.size(); ++i) widest = std::max(widest, xs[i] - xs[i - 1]);
  return widest;
}

TEST(BoxWallSeeding, FloorLayerHasNoGapWhenTheLengthIsAMultipleOfR0) {
  EXPECT_NEAR(widest_floor_gap(1.0, 0.05), 0.05, 1e-12);
}

TEST(BoxWallSeeding, FloorLayerHasNoGapWhenTheLengthIsNotAMultipleOfR0) {
  // 4 m at 23.7 mm is 168.78 r0: 169 particles along the floor, 0.13 % closer than r0.
  const double r0 = 0.0237;
  EXPECT_LE(widest_floor_gap(4.0, r0), r0 * (1.0 + 1e-9));
  EXPECT_GE(widest_floor_gap(4.0, r0), 0.995 * r0);
  // 1.03 m at 0.1 m: 10 particles 0.103 m apart inside, r0 apart beyond the faces.
  EXPECT_LE(widest_floor_gap(1.03, 0.1), 0.103 + 1e-9);
}

}  // namespace
}  // namespace fibresph::geometry
