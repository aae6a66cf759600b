// The cell-grid neighbour search finds exactly the pairs a brute-force search finds, also across
// periodic boundaries.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "sim/neighbours.hpp"

namespace fibresph {
namespace {

template <int D>
void compare_with_brute_force(const std::array<bool, D>& periodic) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  ParticleSet<D> particles;
  const int n = 600;
  particles.fluid_count = 400;
  particles.position.resize(D, n);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < D; ++k) particles.position(k, i) = u(rng);
  particles.kind.assign(n, ParticleKind::fluid);
  Domain<D> domain;
  domain.lower.setZero();
  domain.upper.setOnes();
  domain.periodic = periodic;
  const Kernel<D> kernel(KernelType::wendland_c2, 0.06);
  NeighbourList<D> list;
  list.build(particles, domain, kernel);
  for (int a = 0; a < particles.fluid_count; ++a) {
    std::set<int> found, expected;
    for (int p = list.begin(a); p < list.end(a); ++p) {
      found.insert(list.neighbour(p));
      EXPECT_NEAR(list.distance(p), list.r(p).norm(), 1e-14);
    }
    for (int b = 0; b < n; ++b)
      if (b != a && domain.displacement(particles.position.col(a), particles.position.col(b)).norm() < kernel.support())
        expected.insert(b);
    ASSERT_EQ(found, expected) << "particle " << a;
  }
}

TEST(Neighbours, MatchBruteForce2D) { compare_with_brute_force<2>({false, false}); }
TEST(Neighbours, MatchBruteForcePeriodic2D) { compare_with_brute_force<2>({true, false}); }
TEST(Neighbours, MatchBruteForcePeriodic3D) { compare_with_brute_force<3>({true, false, true}); }

}  // namespace
}  // namespace fibresph
