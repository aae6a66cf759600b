// Spray (sim/spray.hpp): an open-surface particle with only surface particles (or none) within
// the support is spray; a wall neighbour, an interior neighbour, a fibre end or an interior
// particle itself is not. Hand-placed particles in a line, r0 = 1, support 2.6.
#include <gtest/gtest.h>

#include "sim/spray.hpp"

namespace fibresph {
namespace {

struct Line {
  ParticleSet<2> particles;
  NeighbourList<2> neighbours;
  Line(const std::vector<double>& x, int fluid, const std::vector<std::uint8_t>& surface) {
    const int n = static_cast<int>(x.size());
    particles.position.resize(2, n);
    for (int i = 0; i < n; ++i) {
      particles.position.col(i) = Vec<2>(x[i], 0.0);
    }
    particles.kind.assign(n, ParticleKind::fluid);
    for (int i = fluid; i < n; ++i) particles.kind[i] = ParticleKind::wall;
    particles.fluid_count = fluid;
    particles.free_surface = surface;
    Domain<2> domain;
    domain.lower = Vec<2>(-10.0, -10.0);
    domain.upper = Vec<2>(40.0, 10.0);
    neighbours.build(particles, domain, Kernel<2>(KernelType::wendland_c2, 1.3));
  }
};

TEST(Spray, SurfaceParticlesOutOfReachOfWallsAndPressureAreSpray) {
  // 0: interior; 1: surface beside it; 2, 3: a surface pair 5 away (a drop); 4: a lone surface
  // particle; 5: a surface particle beside the wall particle 6.
  Line line({0.0, 1.0, 6.0, 7.0, 12.0, 20.0, 21.0}, 6, {0, 1, 1, 1, 1, 1});
  const auto& p = line.particles;
  const auto& nl = line.neighbours;
  EXPECT_FALSE(is_spray(p, nl, 0));  // interior: its pressure is unknown
  EXPECT_FALSE(is_spray(p, nl, 1));  // beside an interior particle
  EXPECT_TRUE(is_spray(p, nl, 2));
  EXPECT_TRUE(is_spray(p, nl, 3));
  EXPECT_TRUE(is_spray(p, nl, 4));
  EXPECT_FALSE(is_spray(p, nl, 5));  // beside a wall
}

TEST(Spray, FibreEndsAndInclusionMembersAreNeverSpray) {
  Line line({0.0, 10.0, 20.0}, 3, {1, 1, 1});
  auto& p = line.particles;
  p.fibre_id = {-1, 0, -1};
  p.inclusion_id = {-1, -1, 0};
  EXPECT_TRUE(is_spray(p, line.neighbours, 0));
  EXPECT_FALSE(is_spray(p, line.neighbours, 1));
  EXPECT_FALSE(is_spray(p, line.neighbours, 2));
}

}  // namespace
}  // namespace fibresph
