// Preconditioned conjugate gradients from Eigen, warm-started from the previous solution.
#include <cmath>

#include <Eigen/IterativeLinearSolvers>

#include "sim/linear_solver.hpp"

namespace fibresph {

namespace {
template <class Preconditioner>
class ConjugateGradientSolver final : public LinearSolver {
 public:
  explicit ConjugateGradientSolver(const LinearSolverSettings& settings) : tolerance_(settings.tolerance) {
    cg_.setTolerance(settings.tolerance);
    cg_.setMaxIterations(settings.max_iterations);
  }
  bool compute(const SparseMatrix& a) override {
    matrix_ = &a;
    cg_.compute(a);
    return cg_.info() == Eigen::Success;
  }
  SolveReport solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) override {
    SolveReport report;
    if (b.norm() == 0.0) {
      x.setZero();
      report.converged = true;
      return report;
    }
    x = cg_.solveWithGuess(b, x);
    report.iterations = static_cast<int>(cg_.iterations());
    report.residual = relative_residual(*matrix_, b, x);
    report.converged = cg_.info() == Eigen::Success && std::isfinite(report.residual);
    return report;
  }
  SolveReport solve_to(const Eigen::VectorXd& b, Eigen::VectorXd& x, double tolerance) override {
    cg_.setTolerance(tolerance);
    const SolveReport report = solve(b, x);
    cg_.setTolerance(tolerance_);
    return report;
  }

 private:
  double tolerance_;  // the settings'
  const SparseMatrix* matrix_ = nullptr;
  Eigen::ConjugateGradient<SparseMatrix, Eigen::Lower | Eigen::Upper, Preconditioner> cg_;
};
}  // namespace

std::unique_ptr<LinearSolver> make_cg_ichol_solver(const LinearSolverSettings& settings) {
  return std::make_unique<ConjugateGradientSolver<Eigen::IncompleteCholesky<double>>>(settings);
}
std::unique_ptr<LinearSolver> make_cg_jacobi_solver(const LinearSolverSettings& settings) {
  return std::make_unique<ConjugateGradientSolver<Eigen::DiagonalPreconditioner<double>>>(settings);
}

}  // namespace fibresph
