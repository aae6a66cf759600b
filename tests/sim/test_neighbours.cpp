// The cell-grid neighbour search finds exactly the pairs a brute-force search finds, also across
// periodic boundaries; and the same list, pair for pair in the same order, at any thread count and
// when a list is rebuilt in place (its buffers reused) after the particles moved.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <random>
#include <set>

#include "sim/neighbours.hpp"

namespace fibresph {
namespace {

template <int D>
ParticleSet<D> random_particles(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  ParticleSet<D> particles;
  const int n = 600;
  particles.fluid_count = 400;
  particles.position.resize(D, n);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < D; ++k) particles.position(k, i) = u(rng);
  particles.kind.assign(n, ParticleKind::fluid);
  return particles;
}

template <int D>
Domain<D> unit_box(const std::array<bool, D>& periodic) {
  Domain<D> domain;
  domain.lower.setZero();
  domain.upper.setOnes();
  domain.periodic = periodic;
  return domain;
}

template <int D>
void expect_same_list(const NeighbourList<D>& a, const NeighbourList<D>& b) {
  ASSERT_EQ(a.rows(), b.rows());
  ASSERT_EQ(a.pair_count(), b.pair_count());
  for (int row = 0; row < a.rows(); ++row) {
    ASSERT_EQ(a.begin(row), b.begin(row)) << "row " << row;
    ASSERT_EQ(a.end(row), b.end(row)) << "row " << row;
  }
  for (int p = 0; p < a.pair_count(); ++p) {
    ASSERT_EQ(a.neighbour(p), b.neighbour(p)) << "pair " << p;
    // Bit for bit: the same arithmetic on the same numbers, whichever thread did it.
    ASSERT_EQ(a.distance(p), b.distance(p));
    ASSERT_EQ(a.w(p), b.w(p));
    ASSERT_EQ(a.f(p), b.f(p));
    ASSERT_TRUE(a.r(p) == b.r(p));
  }
}

template <int D>
void compare_with_brute_force(const std::array<bool, D>& periodic) {
  const ParticleSet<D> particles = random_particles<D>(7);
  const int n = particles.size();
  const Domain<D> domain = unit_box<D>(periodic);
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

TEST(Neighbours, SameListAtAnyThreadCountAndWhenRebuiltInPlace) {
  const Domain<2> domain = unit_box<2>({true, false});
  const Kernel<2> kernel(KernelType::wendland_c2, 0.06);
  const int threads = omp_get_max_threads();
  ParticleSet<2> particles = random_particles<2>(11);
  omp_set_num_threads(1);
  NeighbourList<2> one_thread;
  one_thread.build(particles, domain, kernel);
  NeighbourList<2> reused;
  for (int t : {2, 3, 1}) {
    omp_set_num_threads(t);
    NeighbourList<2> fresh;
    fresh.build(particles, domain, kernel);
    expect_same_list(fresh, one_thread);
    reused.build(particles, domain, kernel);
    expect_same_list(reused, one_thread);
  }
  // The particles move; the list rebuilt in place (kept buffers) is the list built afresh.
  particles = random_particles<2>(12);
  omp_set_num_threads(2);
  reused.build(particles, domain, kernel);
  NeighbourList<2> fresh;
  fresh.build(particles, domain, kernel);
  expect_same_list(reused, fresh);
  omp_set_num_threads(threads);
}

}  // namespace
}  // namespace fibresph
