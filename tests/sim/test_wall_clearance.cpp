// The walls' clearance (boundary.clearance, sim/wall_clearance) on hand-placed particles.
#include <gtest/gtest.h>

#include <vector>

#include "sim/wall_clearance.hpp"
#include "support/hand_made_particles.hpp"

namespace fibresph {
namespace {

// boundary.clearance: a mix particle that has gone closer to a wall surface than the clearance is
// moved back out to it along the wall normal; one above it is left alone, and so is the velocity.
TEST(WallClearance, PutsParticlesBackToTheClearance) {
  const double r0 = 0.01;
  // A floor at y = 0: its wall layer at y = -r0/2.
  std::vector<Vec<2>> wall, normals;
  for (int k = 0; k < 11; ++k) {
    wall.emplace_back((k - 5) * r0, -0.5 * r0);
    normals.emplace_back(0, 1);
  }
  const std::vector<Vec<2>> mix = {Vec<2>(0.001, -0.2 * r0),  // sunk 0.2 r0 below the surface
                                   Vec<2>(0.012, 0.1 * r0),   // above it, closer than the clearance
                                   Vec<2>(-0.02, 0.5 * r0)};  // resting where a mix particle rests
  auto q = testing::hand_made_particles<2>(mix, ParticleKind::fluid, wall, normals, 0.5 * r0);
  q.velocity.col(0) = Vec<2>(0.3, -0.1);
  q.finalise();
  Domain<2> domain;
  domain.lower = Vec<2>(-1, -1);
  domain.upper = Vec<2>(1, 1);
  NeighbourList<2> neighbours;
  neighbours.build(q, domain, Kernel<2>(KernelType::wendland_c2, 1.3 * r0));
  std::vector<char> moved;
  EXPECT_EQ(keep_clear_of_walls(q, domain, neighbours, r0, 0.25 * r0, &moved), 2);
  EXPECT_NEAR(q.position(1, 0), 0.25 * r0, 1e-15);
  EXPECT_NEAR(q.position(0, 0), 0.001, 1e-15);
  EXPECT_NEAR(q.position(1, 1), 0.25 * r0, 1e-15);
  EXPECT_NEAR(q.position(1, 2), 0.5 * r0, 1e-15);
  EXPECT_EQ(moved, (std::vector<char>{1, 1, 0}));
  EXPECT_EQ(q.velocity.col(0), Vec<2>(0.3, -0.1));
  EXPECT_EQ(keep_clear_of_walls(q, domain, neighbours, r0, 0.0), 0);  // off
}

}  // namespace
}  // namespace fibresph
