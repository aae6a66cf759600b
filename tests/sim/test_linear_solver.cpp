// Every linear solver of the registry (cholmod, cg_ichol, cg_jacobi, amg_pcg) on the kind of
// system the PPE gives: a 2D SPH-like Laplacian (all neighbours within 2h = 2.6 dx, ~21 non-zeros
// a row) with a Dirichlet layer along one side, symmetric positive definite.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/linear_solver.hpp"

namespace fibresph {
namespace {

SparseMatrix sph_laplacian(int side) {
  std::vector<Eigen::Triplet<double>> t;
  const int n = side * side;
  for (int i = 0; i < n; ++i) {
    const int x = i % side, y = i / side;
    double diagonal = 0.0;
    for (int dy = -2; dy <= 2; ++dy)
      for (int dx = -2; dx <= 2; ++dx) {
        const double r = std::hypot(dx, dy);
        if ((dx == 0 && dy == 0) || r > 2.6) continue;
        const double w = std::pow(1.0 - r / 2.6, 3);
        diagonal += w;
        const int xb = x + dx, yb = y + dy;
        if (xb < 0 || xb >= side || yb >= side) continue;  // Neumann on three sides
        if (yb < 0) continue;                               // Dirichlet (p = 0) below the bottom row
        t.emplace_back(i, yb * side + xb, -w);
      }
    t.emplace_back(i, i, diagonal);
  }
  SparseMatrix a(n, n);
  a.setFromTriplets(t.begin(), t.end());
  return a;
}

class EverySolver : public ::testing::TestWithParam<std::string> {};

TEST_P(EverySolver, SolvesTheSphLaplacianToItsTolerance) {
  const SparseMatrix a = sph_laplacian(60);
  ASSERT_NEAR((SparseMatrix(a.transpose()) - a).norm(), 0.0, 1e-12);
  Eigen::VectorXd exact(a.rows());
  for (int i = 0; i < a.rows(); ++i) exact[i] = std::sin(0.1 * i) + 1.0;
  const Eigen::VectorXd b = a * exact;
  auto solver = make_linear_solver({GetParam(), 1e-10, 5000});
  ASSERT_TRUE(solver->compute(a));
  Eigen::VectorXd x = Eigen::VectorXd::Zero(a.rows());
  const SolveReport cold = solver->solve(b, x);
  EXPECT_TRUE(cold.converged);
  EXPECT_LE(cold.residual, 1e-9);
  EXPECT_LE((x - exact).cwiseAbs().maxCoeff(), 1e-5 * exact.cwiseAbs().maxCoeff());
  // A warm start at the answer costs (almost) nothing, and a second right-hand side reuses the
  // factorisation or preconditioner.
  const SolveReport warm = solver->solve(b, x);
  EXPECT_TRUE(warm.converged);
  EXPECT_LE(warm.iterations, std::max(1, cold.iterations / 4));
  const Eigen::VectorXd b2 = 2.0 * b;
  Eigen::VectorXd x2 = Eigen::VectorXd::Zero(a.rows());
  EXPECT_TRUE(solver->solve(b2, x2).converged);
  EXPECT_LE((x2 - 2.0 * exact).cwiseAbs().maxCoeff(), 2e-5 * exact.cwiseAbs().maxCoeff());
  RecordProperty("iterations", cold.iterations);
}

class EveryIterativeSolver : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryIterativeSolver, ATooSmallIterationLimitIsReportedAsNotConverged) {
  const SparseMatrix a = sph_laplacian(60);
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(a.rows());
  auto solver = make_linear_solver({GetParam(), 1e-12, 1});
  ASSERT_TRUE(solver->compute(a));
  Eigen::VectorXd x = Eigen::VectorXd::Zero(a.rows());
  EXPECT_FALSE(solver->solve(b, x).converged);
}

TEST(LinearSolvers, AnUnknownNameIsRefused) {
  EXPECT_THROW(make_linear_solver({"gmres_magic", 1e-8, 10}), std::invalid_argument);
  EXPECT_EQ(linear_solver_names().size(), 4u);
}

INSTANTIATE_TEST_SUITE_P(Registry, EverySolver, ::testing::ValuesIn(linear_solver_names()),
                         [](const auto& info) { return info.param; });
// A direct solve has no iteration limit.
INSTANTIATE_TEST_SUITE_P(Registry, EveryIterativeSolver, ::testing::Values("cg_ichol", "cg_jacobi", "amg_pcg"),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace fibresph
