// Every linear solver of the registry (cholmod, cg_ichol, cg_jacobi, amg_pcg) on the kind of
// system the PPE gives (and, below, the implicit viscous system's): a 2D SPH-like Laplacian (all neighbours within 2h = 2.6 dx, ~21 non-zeros
// a row) with a Dirichlet layer along one side, symmetric positive definite.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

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

// The Laplacian with each pair's coefficient scaled by the mean of mu at its two ends, plus a
// mass diagonal: the implicit viscous system of a Bingham mix, whose mu jumps by orders of
// magnitude between plug and sheared zone (the mass term small, 1e-3 of a neighbour's weight).
SparseMatrix variable_coefficient(const SparseMatrix& laplacian, const Eigen::VectorXd& mu) {
  std::vector<Eigen::Triplet<double>> t;
  Eigen::VectorXd diagonal = Eigen::VectorXd::Zero(laplacian.rows());
  for (int j = 0; j < laplacian.outerSize(); ++j)
    for (SparseMatrix::InnerIterator it(laplacian, j); it; ++it)
      if (it.row() != it.col()) {
        const double c = -it.value() * 0.5 * (mu[it.row()] + mu[it.col()]);
        t.emplace_back(it.row(), it.col(), -c);
        diagonal[it.row()] += c;
      }
  for (int i = 0; i < laplacian.rows(); ++i) t.emplace_back(i, i, diagonal[i] + 1e-3);
  SparseMatrix a(laplacian.rows(), laplacian.cols());
  a.setFromTriplets(t.begin(), t.end());
  return a;
}

// The viscous system's layout: two velocity components per particle, interleaved (row 2i + c),
// each the variable-coefficient Laplacian, coupled through the components' sum as the stress form
// couples them: a (x) I2 + 0.1 l (x) [1 1; 1 1], symmetric positive definite (l positive semi-definite).
SparseMatrix two_components(const SparseMatrix& a, const SparseMatrix& l) {
  std::vector<Eigen::Triplet<double>> t;
  for (int j = 0; j < a.outerSize(); ++j)
    for (SparseMatrix::InnerIterator it(a, j); it; ++it)
      for (int c = 0; c < 2; ++c) t.emplace_back(2 * it.row() + c, 2 * it.col() + c, it.value());
  for (int j = 0; j < l.outerSize(); ++j)
    for (SparseMatrix::InnerIterator it(l, j); it; ++it)
      for (int c = 0; c < 2; ++c)
        for (int e = 0; e < 2; ++e) t.emplace_back(2 * it.row() + c, 2 * it.col() + e, 0.1 * it.value());
  SparseMatrix m(2 * a.rows(), 2 * a.cols());
  m.setFromTriplets(t.begin(), t.end());
  return m;
}

// Picard sweeps and steps hand a solver matrices with the same unknowns (compute_same_unknowns);
// whatever it keeps from the earlier ones, each solve must reach the tolerance and the answer,
// also when the matrix changes by orders of magnitude (amg_pcg then builds its hierarchy again).
// unknowns_per_particle 2: the viscous system, two components per particle (amg_pcg coarsens it
// aggressively).
void solve_sequence(const std::string& method, int unknowns_per_particle) {
  const SparseMatrix laplacian = sph_laplacian(40);
  const int points = static_cast<int>(laplacian.rows());
  const int n = points * unknowns_per_particle;
  LinearSolverSettings settings{method, 1e-10, 5000};
  settings.unknowns_per_particle = unknowns_per_particle;
  auto solver = make_linear_solver(settings);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  for (int k = 0; k < 8; ++k) {
    Eigen::VectorXd exact(n);
    for (int i = 0; i < n; ++i) exact[i] = std::cos(0.07 * i + 0.3 * k) + 0.5;
    Eigen::VectorXd mu(points);
    for (int i = 0; i < points; ++i) {
      mu[i] = 1.0 + 0.1 * std::sin(0.05 * i + k);   // nearby matrices, k = 0..5
      if (k >= 6 && (i / 40) % 8 < 4 && i % 40 < 30) mu[i] *= 1e6;  // plugs appear: another matrix altogether
    }
    const SparseMatrix scalar = variable_coefficient(laplacian, mu);
    const SparseMatrix a = unknowns_per_particle == 1 ? scalar : two_components(scalar, laplacian);
    const Eigen::VectorXd b = a * exact;
    ASSERT_TRUE(k == 0 ? solver->compute(a) : solver->compute_same_unknowns(a));
    const SolveReport report = solver->solve(b, x);
    EXPECT_TRUE(report.converged) << "matrix " << k;
    EXPECT_LE(report.residual, 1e-9) << "matrix " << k;
    // With plugs the condition number is about 1e9, and a residual of 1e-10 bounds the error less tightly.
    EXPECT_LE((x - exact).cwiseAbs().maxCoeff(), (k < 6 ? 1e-5 : 1e-2) * exact.cwiseAbs().maxCoeff()) << "matrix " << k;
  }
}

TEST_P(EverySolver, SolvesEveryMatrixOfASequenceWithTheSameUnknowns) { solve_sequence(GetParam(), 1); }

TEST_P(EverySolver, SolvesEveryMatrixOfASequenceOfTwoComponentSystems) { solve_sequence(GetParam(), 2); }

// Each column's entries reversed, the diagonal among them: the order in which the PPE is written
// (the neighbour search's) for a solver that takes entries in any order.
SparseMatrix in_search_order(SparseMatrix a) {
  for (int j = 0; j < a.outerSize(); ++j) {
    const int first = a.outerIndexPtr()[j], last = a.outerIndexPtr()[j + 1];
    std::reverse(a.innerIndexPtr() + first, a.innerIndexPtr() + last);
    std::reverse(a.valuePtr() + first, a.valuePtr() + last);
  }
  return a;
}

// A checkpoint carries what a solver keeps between computes (KeptPreconditioner); a new solver
// given it must solve the rest of the sequence exactly as the one it was taken from: same
// iterations, same answer to the last bit. amg_pcg must keep its hierarchy through the nearby
// matrices, or the test would not test it.
TEST_P(EverySolver, ASolverRestoredFromWhatItKeptSolvesOnBitForBit) {
  const SparseMatrix laplacian = sph_laplacian(30);
  const int n = static_cast<int>(laplacian.rows());
  const LinearSolverSettings settings{GetParam(), 1e-10, 5000};
  auto original = make_linear_solver(settings);
  std::unique_ptr<LinearSolver> restored;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n), y;
  for (int k = 0; k < 8; ++k) {
    Eigen::VectorXd mu(n), exact(n);
    for (int i = 0; i < n; ++i) {
      mu[i] = 1.0 + 0.1 * std::sin(0.05 * i + k);
      exact[i] = std::cos(0.07 * i + 0.3 * k) + 0.5;
    }
    SparseMatrix a = variable_coefficient(laplacian, mu);
    if (!original->needs_sorted_entries()) a = in_search_order(a);
    const Eigen::VectorXd b = a * exact;
    if (k == 4) {
      const KeptPreconditioner kept = original->kept_preconditioner();
      if (GetParam() == "amg_pcg") {
        ASSERT_EQ(kept.rows(), n) << "no hierarchy kept after four nearby matrices";
      }
      restored = make_linear_solver(settings);
      restored->restore_preconditioner(kept);
      y = x;
    }
    ASSERT_TRUE(k == 0 ? original->compute(a) : original->compute_same_unknowns(a));
    const SolveReport report = original->solve(b, x);
    ASSERT_TRUE(report.converged) << "matrix " << k;
    if (!restored) continue;
    ASSERT_TRUE(restored->compute_same_unknowns(a));
    const SolveReport again = restored->solve(b, y);
    EXPECT_EQ(again.iterations, report.iterations) << "matrix " << k;
    EXPECT_EQ(std::memcmp(x.data(), y.data(), sizeof(double) * n), 0) << "matrix " << k;
  }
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
