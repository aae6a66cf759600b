#pragma once
// Sparse symmetric positive-definite solvers, selectable by name (the PPE and the implicit viscous
// system both are SPD). One virtual call per solve, never per particle.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/SparseCore>

#include "sim/settings.hpp"

namespace fibresph {

using SparseMatrix = Eigen::SparseMatrix<double>;

struct SolveReport {
  int iterations = 0;    // 1 for a direct solve
  double residual = 0.0; // relative residual |Ax - b| / |b|
  bool converged = false;
};

class LinearSolver {
 public:
  virtual ~LinearSolver() = default;
  // Factorises (direct) or builds the preconditioner (Krylov) for a; a must outlive the solves.
  // Returns false when a cannot be factorised (not positive definite).
  virtual bool compute(const SparseMatrix& a) = 0;
  // The same, for a matrix whose unknowns are those of the last compute, in the same order (only
  // coefficients and pattern changed: the viscous system of the next Picard sweep or step). A
  // Krylov solver may then keep the preconditioner it built for an earlier matrix, as long as
  // its solves still converge nearly as fast as right after a fresh build.
  virtual bool compute_same_unknowns(const SparseMatrix& a) { return compute(a); }
  // Whether a matrix given to compute must have each column's entries in row order, as Eigen's
  // and CHOLMOD's factorisations assume. hypre's IJ interface takes them in any order, so a
  // matrix written in the neighbour search's order may skip the sort.
  virtual bool needs_sorted_entries() const { return true; }
  // Solves with the last computed matrix, as often as needed; x holds the initial guess on entry
  // (warm start for Krylov methods) and the solution on exit.
  virtual SolveReport solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) = 0;
};

using LinearSolverFactory = std::function<std::unique_ptr<LinearSolver>(const LinearSolverSettings&)>;

// The registry: one line per back-end.
std::vector<std::string> linear_solver_names();
std::unique_ptr<LinearSolver> make_linear_solver(const LinearSolverSettings& settings);

std::unique_ptr<LinearSolver> make_cholmod_solver(const LinearSolverSettings& settings);
std::unique_ptr<LinearSolver> make_cg_ichol_solver(const LinearSolverSettings& settings);
std::unique_ptr<LinearSolver> make_cg_jacobi_solver(const LinearSolverSettings& settings);
std::unique_ptr<LinearSolver> make_amg_pcg_solver(const LinearSolverSettings& settings);  // hypre BoomerAMG

double relative_residual(const SparseMatrix& a, const Eigen::VectorXd& b, const Eigen::VectorXd& x);

}  // namespace fibresph
