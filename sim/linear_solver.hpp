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

// What a Krylov solver keeps from one compute to the next: a preconditioner built for an earlier
// matrix, with its record of how well it still does (amg_pcg's kept multigrid hierarchy). Held
// as the matrix it was built for, rows in the solver's own entry order, so that a checkpoint can
// carry it and a resumed run rebuilds the very same preconditioner: its next solves then go as
// the uninterrupted run's do, bit for bit. Empty when nothing is kept.
struct KeptPreconditioner {
  std::vector<int> row_start;  // n + 1 offsets into column and value
  std::vector<int> column;
  std::vector<double> value;
  std::vector<int> fresh_iterations;  // of the solves right after the build, in order
  int extra_iterations = 0;           // taken since, beyond those
  bool empty() const { return row_start.empty(); }
  int rows() const { return empty() ? 0 : static_cast<int>(row_start.size()) - 1; }
};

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
  // The preconditioner kept for the next compute_same_unknowns (empty: none, or a solver that
  // keeps nothing between computes), and its restoration in a new solver, before its first
  // compute (a resumed run).
  virtual KeptPreconditioner kept_preconditioner() const { return {}; }
  virtual void restore_preconditioner(const KeptPreconditioner&) {}
  // Drops what is kept: the next compute starts afresh, as a new solver's would.
  virtual void forget_preconditioner() {}
  // Solves with the last computed matrix, as often as needed; x holds the initial guess on entry
  // (warm start for Krylov methods) and the solution on exit.
  virtual SolveReport solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) = 0;
  // The same to the relative residual given instead of the settings' (the PPE in flow); a direct
  // solver solves exactly anyway.
  virtual SolveReport solve_to(const Eigen::VectorXd& b, Eigen::VectorXd& x, double /*tolerance*/) {
    return solve(b, x);
  }
};

using LinearSolverFactory = std::function<std::unique_ptr<LinearSolver>(const LinearSolverSettings&)>;

// The registry: one line per back-end.
std::vector<std::string> linear_solver_names();
std::unique_ptr<LinearSolver> make_linear_solver(const LinearSolverSettings& settings);

std::unique_ptr<LinearSolver> make_cholmod_solver(const LinearSolverSettings& settings);
std::unique_ptr<LinearSolver> make_cg_ichol_solver(const LinearSolverSettings& settings);
std::unique_ptr<LinearSolver> make_cg_jacobi_solver(const LinearSolverSettings& settings);
std::unique_ptr<LinearSolver> make_amg_pcg_solver(const LinearSolverSettings& settings);  // hypre BoomerAMG

// Starts what the solvers need once per process, MPI and hypre (MPI_Init alone takes 0.29 s on the
// 2-core machine), which the first amg_pcg solver would otherwise start: a benchmark calls it
// before its first timed run, so that no run pays for it.
void start_solver_libraries();

double relative_residual(const SparseMatrix& a, const Eigen::VectorXd& b, const Eigen::VectorXd& x);

// Orders the entries first..last of a compressed row (or column) by index, as a matrix for a
// solver that needs_sorted_entries() must have them (insertion sort: a row of a particle system
// holds a few tens of entries, nearly in order).
inline void sort_entries(int* index, double* value, int first, int last) {
  for (int i = first + 1; i < last; ++i) {
    const int c = index[i];
    const double v = value[i];
    int j = i;
    for (; j > first && index[j - 1] > c; --j) {
      index[j] = index[j - 1];
      value[j] = value[j - 1];
    }
    index[j] = c;
    value[j] = v;
  }
}

}  // namespace fibresph
