// The strain operator of the exact yield (sim/strain_operator.hpp) on a hand-placed lattice: exact
// for a linear velocity field where the support is full; its adjoint, the discrete divergence of a
// stress, conserves momentum between mix particles; a no-slip floor holds a uniform flow through
// the ghosts of its first rows only, and a floor moving with the flow does not (the offset d).
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "sim/strain_operator.hpp"
#include "sim/walls.hpp"
#include "support/hand_made_particles.hpp"
#include "support/hand_made_step.hpp"

namespace fibresph {
namespace {

constexpr double r0 = 0.01;
constexpr int side = 15;

struct Lattice : testing::HandMadeStep {
  StrainOperator<2> op;

  explicit Lattice(bool with_floor, Vec<2> floor_velocity = Vec<2>::Zero()) {
    settings.r0 = r0;
    settings.domain.upper = Vec<2>(1.0, 1.0);
    walls[0].velocity = floor_velocity;
    q = testing::block_of_mix(side, r0, with_floor, 2411.0 * r0 * r0);
    prepare();
  }
  void assemble() {
    const WallModel<2> model(q, walls, r0);
    op.assemble(step(model, 1e-3), {});
  }
  Eigen::VectorXd velocity() const { return Eigen::Map<const Eigen::VectorXd>(q.velocity.data(), 2 * q.fluid_count); }
  bool full_support(int a) const {
    const Vec<2> x = q.position.col(a);
    const double margin = 2.0 * settings.h();
    return x[0] > 0.3 + margin && x[0] < 0.3 + (side - 1) * r0 - margin && x[1] > 0.3 + margin && x[1] < 0.3 + side * r0 - margin;
  }
};

TEST(StrainOperator, IsExactForALinearFieldWithAFullSupport) {
  Lattice lattice(false);
  Mat<2> A;
  A << 0.7, -1.3, 2.1, 0.4;
  for (int a = 0; a < lattice.q.fluid_count; ++a)
    lattice.q.velocity.col(a) = A * lattice.q.position.col(a) + Vec<2>(0.2, -0.1);
  lattice.assemble();
  const Eigen::VectorXd strain = lattice.op.strain * lattice.velocity() + lattice.op.wall_strain;
  const Eigen::VectorXd divergence = lattice.op.divergence * lattice.velocity() + lattice.op.wall_divergence;
  const Mat<2> expected = 0.5 * (A + A.transpose()) - 0.5 * A.trace() * Mat<2>::Identity();
  int checked = 0;
  for (int a = 0; a < lattice.q.fluid_count; ++a) {
    if (!lattice.full_support(a)) continue;
    EXPECT_LT((StrainOperator<2>::tensor(strain, a) - expected).norm(), 1e-9) << "particle " << a;
    EXPECT_NEAR(divergence[a], A.trace(), 1e-9) << "particle " << a;
    ++checked;
  }
  EXPECT_GT(checked, 20);
  // Where the support is truncated (the block's edges) the corrected gradient is still exact.
  EXPECT_LT((StrainOperator<2>::tensor(strain, 0) - expected).norm(), 1e-9);
}

TEST(StrainOperator, ItsDivergenceOfAStressConservesMomentum) {
  Lattice lattice(false);
  lattice.assemble();
  std::mt19937 random(7);
  std::uniform_real_distribution<double> draw(-100.0, 100.0);
  Eigen::VectorXd stress(4 * lattice.q.fluid_count);
  for (int a = 0; a < lattice.q.fluid_count; ++a) {
    Mat<2> s;
    s << draw(random), draw(random), 0.0, draw(random);
    s(1, 0) = s(0, 1);
    StrainOperator<2>::set_tensor(stress, a, s);
  }
  const Eigen::VectorXd force = lattice.op.strain.transpose() * stress;  // -V div s, per particle and component
  double total_x = 0.0, total_y = 0.0, scale = 0.0;
  for (int a = 0; a < lattice.q.fluid_count; ++a) {
    total_x += force[2 * a];
    total_y += force[2 * a + 1];
    scale += std::abs(force[2 * a]) + std::abs(force[2 * a + 1]);
  }
  EXPECT_GT(scale, 0.0);
  EXPECT_LT(std::abs(total_x), 1e-12 * scale);
  EXPECT_LT(std::abs(total_y), 1e-12 * scale);
}

TEST(StrainOperator, ANoSlipFloorShearsOnlyItsFirstRowsAndAMovingOneNone) {
  const Vec<2> flow(0.05, 0.0);
  for (const bool moving : {false, true}) {
    Lattice lattice(true, moving ? flow : Vec<2>::Zero());
    for (int a = 0; a < lattice.q.fluid_count; ++a) lattice.q.velocity.col(a) = flow;
    lattice.assemble();
    const Eigen::VectorXd strain = lattice.op.strain * lattice.velocity() + lattice.op.wall_strain;
    double near = 0.0, far = 0.0;
    for (int a = 0; a < lattice.q.fluid_count; ++a) {
      double& worst = lattice.q.position(1, a) - 0.3 < 2.0 * lattice.settings.h() ? near : far;
      worst = std::max(worst, StrainOperator<2>::tensor(strain, a).norm());
    }
    EXPECT_LT(far, 1e-12) << (moving ? "moving" : "fixed") << " floor";
    if (moving)
      EXPECT_LT(near, 1e-12);
    else
      EXPECT_GT(near, 0.1 * flow[0] / r0);  // the floor's shear, about u / d at the first row
  }
}

}  // namespace
}  // namespace fibresph
