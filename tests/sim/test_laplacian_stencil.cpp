// The Laplacian stencil that the PPE and the viscous term share (sim/laplacian_stencil.hpp), on a
// hand-placed lattice: exact for a quadratic with a full support (the normalisation), zero for a
// linear field there, and at a free surface (the block's corner and edge and the row inside it) off for
// a linear field by exactly s_a . grad f, the deferred correction's term, which puts it back to 0.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/laplacian_stencil.hpp"
#include "sim/settings.hpp"
#include "support/hand_made_particles.hpp"

namespace fibresph {
namespace {

constexpr double r0 = 0.01;
constexpr int side = 15;

struct Lattice {
  SimulationSettings<2> settings;
  ParticleSet<2> q;
  NeighbourList<2> neighbours;
  Eigen::VectorXd volume;
  Lattice() {
    settings.r0 = r0;
    std::vector<Vec<2>> mix;
    for (int i = 0; i < side; ++i)
      for (int j = 0; j < side; ++j) mix.push_back(Vec<2>(0.2 + i * r0, 0.2 + j * r0));
    q = testing::hand_made_particles<2>(mix, ParticleKind::fluid, {}, {}, 0.5 * r0, 2411.0 * r0 * r0);
    q.finalise();
    neighbours.build(q, settings.domain, Kernel<2>(settings.kernel, settings.h()));
    volume = q.mass.cwiseQuotient(q.density);
  }
  int at(int i, int j) const { return i * side + j; }
  template <class Field>
  double laplacian(int a, const LaplacianStencil<2>& stencil, Field f) const {
    double sum = 0.0;
    for (int p = neighbours.begin(a); p < neighbours.end(a); ++p) {
      const int b = neighbours.neighbour(p);
      sum += volume[b] * stencil.weight(neighbours, p) * (f(q.position.col(b)) - f(q.position.col(a)));
    }
    return sum;
  }
  Vec<2> truncation(int a, const LaplacianStencil<2>& stencil) const {  // s_a
    Vec<2> s = Vec<2>::Zero();
    for (int p = neighbours.begin(a); p < neighbours.end(a); ++p)
      s += volume[neighbours.neighbour(p)] * stencil.weight(neighbours, p) * neighbours.r(p);
    return s;
  }
};

TEST(LaplacianStencil, ExactForAQuadraticAndZeroForALinearFieldWithAFullSupport) {
  const Lattice l;
  const LaplacianStencil<2> stencil(Kernel<2>(l.settings.kernel, l.settings.h()), r0);
  const int centre = l.at(side / 2, side / 2);
  const Vec<2> x0 = l.q.position.col(centre);
  // f = 3 (x - x0)^2 + (y - y0)^2 + 2 (x - x0)(y - y0): lap f = 8.
  auto quadratic = [&](const Vec<2>& x) {
    const Vec<2> d = x - x0;
    return 3.0 * d[0] * d[0] + d[1] * d[1] + 2.0 * d[0] * d[1];
  };
  EXPECT_NEAR(l.laplacian(centre, stencil, quadratic), 8.0, 1e-9 * 8.0);
  auto linear = [](const Vec<2>& x) { return 5.0 * x[0] - 2.0 * x[1] + 1.0; };
  EXPECT_LT(std::abs(l.laplacian(centre, stencil, linear)), 1e-9 * 5.0 / r0);
  EXPECT_LT(l.truncation(centre, stencil).norm(), 1e-12);
}

TEST(LaplacianStencil, AtAFreeSurfaceTheTruncationTermIsWhatALinearFieldMisses) {
  const Lattice l;
  const LaplacianStencil<2> stencil(Kernel<2>(l.settings.kernel, l.settings.h()), r0);
  const Vec<2> gradient(5.0, -2.0);
  auto linear = [&](const Vec<2>& x) { return gradient.dot(x) + 1.0; };
  for (int a : {l.at(0, 0), l.at(0, side / 2), l.at(1, side / 2)}) {
    const double plain = l.laplacian(a, stencil, linear);
    const double corrected = plain + l.truncation(a, stencil).dot(gradient);
    // The truncated support's error is O(|grad f| / r0): measured 0.40, 0.86 and 0.067 of it.
    EXPECT_GT(std::abs(plain), 0.05 * gradient.norm() / r0);
    EXPECT_LT(std::abs(corrected), 1e-9 * std::abs(plain));
  }
}

}  // namespace
}  // namespace fibresph
