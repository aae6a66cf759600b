// The kernel-gradient correction (sim/kinematics.hpp, Bonet & Lok 1999) on a few dozen hand-placed
// particles: the corrected gradient of a linear field is exact at every particle of a perturbed
// lattice, edges and corners included, where the plain SPH gradient is off by tens of per cent;
// the position divergence tr M_a is 2 inside and falls at the free edges (free-surface flag).
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "sim/kernel.hpp"
#include "sim/kinematics.hpp"
#include "sim/neighbours.hpp"

namespace fibresph {
namespace {

constexpr double r0 = 0.1;
constexpr int side = 8;

// side x side mix particles on the r0 lattice, each moved by up to `jitter` r0 along each axis.
ParticleSet<2> lattice(double jitter) {
  ParticleSet<2> q;
  const int n = side * side;
  q.position.resize(2, n);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> u(-jitter * r0, jitter * r0);
  for (int i = 0; i < side; ++i)
    for (int j = 0; j < side; ++j) q.position.col(i * side + j) = Vec<2>((i + 0.5) * r0 + u(random), (j + 0.5) * r0 + u(random));
  q.velocity = VecArray<2>::Zero(2, n);
  q.kind.assign(n, ParticleKind::fluid);
  q.fluid_count = n;
  return q;
}

struct Operators {
  ParticleSet<2> particles;
  NeighbourList<2> neighbours;
  KernelCorrection<2> correction;
  Eigen::VectorXd volume;
  explicit Operators(double jitter, bool corrected) : particles(lattice(jitter)) {
    Domain<2> domain;
    domain.lower = Vec<2>(-1.0, -1.0);
    domain.upper = Vec<2>(2.0, 2.0);
    neighbours.build(particles, domain, Kernel<2>(KernelType::wendland_c2, 1.3 * r0));
    volume = Eigen::VectorXd::Constant(particles.size(), r0 * r0);
    correction.compute(neighbours, volume, corrected);
  }
  // sum_b V_b (f_b - f_a) L_a grad_a W_ab
  Vec<2> gradient(int a, double (*f)(const Vec<2>&)) const {
    Vec<2> g = Vec<2>::Zero();
    for (int p = neighbours.begin(a); p < neighbours.end(a); ++p) {
      const int b = neighbours.neighbour(p);
      g += volume[b] * (f(particles.position.col(b)) - f(particles.position.col(a))) * correction.corrected_gradient(a, p, neighbours);
    }
    return g;
  }
};

double linear(const Vec<2>& x) { return 3.0 + 2.0 * x[0] - 5.0 * x[1]; }

TEST(KernelCorrection, GradientOfALinearFieldIsExactAtEveryParticle) {
  const Operators ops(0.1, true);
  const Vec<2> exact(2.0, -5.0);
  double worst = 0.0;
  for (int a = 0; a < ops.particles.fluid_count; ++a) worst = std::max(worst, (ops.gradient(a, linear) - exact).norm());
  EXPECT_LT(worst, 1e-10 * exact.norm());
}

TEST(KernelCorrection, PlainGradientIsOffAtTheEdgesAndTheDivergenceFlagsThem) {
  const Operators plain(0.0, false);
  const Vec<2> exact(2.0, -5.0);
  const int corner = 0, inside = 3 * side + 3;
  EXPECT_GT((plain.gradient(corner, linear) - exact).norm(), 0.2 * exact.norm());
  EXPECT_LT((plain.gradient(inside, linear) - exact).norm(), 0.05 * exact.norm());
  // Full support: D in the continuum; the r0 lattice's sum of the Wendland C2 moment at h = 1.3 r0
  // is 2.6 % short of it (1.948).
  const auto& divergence = plain.correction.position_divergence;
  EXPECT_NEAR(divergence[inside], 2.0, 0.03 * 2.0);
  EXPECT_NEAR(divergence[inside + 1], divergence[inside], 1e-12);  // the same support, the same sum
  std::printf("div r: inside %.4f, edge %.4f, corner %.4f\n", divergence[inside], divergence[3], divergence[corner]);
  EXPECT_LT(divergence[3], 0.75 * divergence[inside]);       // an edge: half the support beyond it
  EXPECT_LT(divergence[corner], 0.5 * divergence[inside]);   // a corner: three quarters
}

}  // namespace
}  // namespace fibresph
