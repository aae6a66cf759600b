// Conjugate gradients preconditioned by one V-cycle of hypre's BoomerAMG (algebraic multigrid):
// the iteration count stays near constant as N grows, so the PPE cost grows like N
// (../shared/TOOLCHAIN.md: 14-15 iterations from 4e3 to 1e6 unknowns). hypre is built on MPI; fibresph runs
// it on one process (MPI_COMM_SELF), initialising MPI on first use.
#include <mpi.h>

#include <HYPRE.h>
#include <HYPRE_IJ_mv.h>
#include <HYPRE_parcsr_ls.h>
#include <_hypre_parcsr_mv.h>

// load_matrix builds hypre's ParCSR matrix itself (its internal header), passing the row
// partition from the stack: hypre copies it into the matrix from release 2.22 on; earlier
// releases kept the pointer and freed it with the matrix.
#if !defined(HYPRE_RELEASE_NUMBER) || HYPRE_RELEASE_NUMBER < 22200
#error "fibresph needs hypre 2.22 or newer (Debian 12 has 2.26)"
#endif

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <mutex>
#include <vector>

#include "sim/linear_solver.hpp"

namespace fibresph {

namespace {

void start_hypre() {
  static std::once_flag once;
  std::call_once(once, [] {
    int initialised = 0;
    MPI_Initialized(&initialised);
    if (!initialised) {
      // PMIx's shared-memory store makes segment files under the session directory: under a
      // file-size limit (ulimit -f, as a full disk is simulated in the tests) or without room
      // there, MPI_Init fails and the run ends with SIGXFSZ before it starts. A single process
      // needs no shared store; the hash store keeps it in memory. A user's setting wins.
      setenv("PMIX_MCA_gds", "hash", 0);
      MPI_Init(nullptr, nullptr);
      std::atexit([] {
        int finalised = 0;
        MPI_Finalized(&finalised);
        if (!finalised) MPI_Finalize();
      });
    }
    HYPRE_Init();
  });
}

// The multigrid set-up (coarsening, interpolation, coarse operators) costs about ten V-cycles
// (measured on the casting's PPE and viscous systems: 12 and 10). For a matrix with the same
// unknowns as the last one (compute_same_unknowns: the viscous system of the next Picard sweep,
// the PPE of the next step), the hierarchy built for an earlier matrix is kept as the
// preconditioner: a V-cycle of any fixed SPD matrix is a valid CG preconditioner, and one of a
// nearby matrix is nearly as good. Each solve with a kept hierarchy is compared with the solve in
// the same place after the last build (the first solve after a compute, the second, ...); the
// hierarchy is rebuilt at the next compute once the iterations taken beyond those add up to more
// than a set-up costs, and at once when a solve does not converge within twice the iterations
// taken after the build (plus ten).
class HypreAmgPcgSolver final : public LinearSolver {
 public:
  explicit HypreAmgPcgSolver(const LinearSolverSettings& settings) : settings_(settings) { start_hypre(); }
  ~HypreAmgPcgSolver() override {
    destroy_solvers();
    if (current_ != built_for_) destroy_matrix(current_);
    destroy_matrix(built_for_);
    destroy_vectors();
  }

  bool compute(const SparseMatrix& a) override { return build(a, false); }
  bool compute_same_unknowns(const SparseMatrix& a) override { return build(a, true); }
  bool needs_sorted_entries() const override { return false; }
  KeptPreconditioner kept_preconditioner() const override;
  void restore_preconditioner(const KeptPreconditioner& kept) override;
  void forget_preconditioner() override { stale_ = true; }  // rebuilt at the next compute

  SolveReport solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) override {
    return solve_to(b, x, settings_.tolerance);
  }
  SolveReport solve_to(const Eigen::VectorXd& b, Eigen::VectorXd& x, double tolerance) override {
    tolerance_ = tolerance;
    SolveReport report;
    if (n_ == 0) {
      report.converged = true;
      return report;
    }
    if (x.size() != b.size()) x = Eigen::VectorXd::Zero(b.size());
    const int place = solve_index_++;
    if (built_for_this_matrix_) {
      report = pcg_solve(b, x, settings_.max_iterations);
      fresh_iterations_.push_back(report.iterations);
      return report;
    }
    const int fresh = fresh_iterations_.empty() ? 0 : fresh_iterations_[std::min<std::size_t>(place, fresh_iterations_.size() - 1)];
    guess_ = x;  // storage kept from solve to solve: no allocation in the step
    report = pcg_solve(b, x, std::min(settings_.max_iterations, 2 * fresh + 10));
    if (report.converged) {
      extra_iterations_ += std::max(0, report.iterations - fresh);
      if (extra_iterations_ > setup_cost_iterations) stale_ = true;
      return report;
    }
    // The kept hierarchy no longer preconditions this matrix: build it for this one.
    const int stale_iterations = report.iterations;
    destroy_solvers();
    create_solvers();
    set_up_multigrid();
    built_for_this_matrix_ = true;
    x = guess_;
    report = pcg_solve(b, x, settings_.max_iterations);
    fresh_iterations_.assign(place + 1, report.iterations);
    report.iterations += stale_iterations;
    return report;
  }

 private:
  bool build(const SparseMatrix& a, bool same_unknowns) {
    matrix_ = &a;
    const HYPRE_BigInt n = static_cast<HYPRE_BigInt>(a.rows());
    const bool keep = same_unknowns && !stale_ && amg_ && n == n_;
    if (current_ != built_for_) destroy_matrix(current_);
    current_ = nullptr;
    if (!keep) {
      destroy_solvers();
      destroy_matrix(built_for_);
      built_for_ = nullptr;
    }
    if (n != n_) destroy_vectors();
    n_ = n;
    if (n_ == 0) return true;
    make_vectors();
    // The matrix is symmetric: its compressed columns are its rows.
    load_matrix(a.outerIndexPtr(), a.innerIndexPtr(), a.valuePtr());
    solve_index_ = 0;
    built_for_this_matrix_ = !keep;
    if (!keep) {
      create_solvers();
      set_up_multigrid();
    } else {
      // The new operator for CG; the preconditioner's set-up is the no-op (the kept hierarchy).
      HYPRE_ParCSRPCGSetup(pcg_, current_, vector(b_), vector(x_));
    }
    return true;
  }

  void make_vectors() {
    if (b_) return;
    b_ = make_vector();
    x_ = make_vector();
    rows_.resize(n_);
    for (HYPRE_BigInt r = 0; r < n_; ++r) rows_[r] = r;
  }

  // current_ := the n_ rows given as compressed rows (row_start, column, value), as the ParCSR
  // matrix of one process: every entry in its diagonal block, each row's diagonal entry first (as
  // BoomerAMG's smoothers read it) and the others in the order given, as HYPRE_IJMatrixAssemble
  // puts them, so that the matrix is the one the IJ interface would give, without the IJ
  // interface's auxiliary copy and per-entry search (4 % of a step of the peers' dam break).
  void load_matrix(const int* row_start, const int* column, const double* value) {
    HYPRE_BigInt starts[2] = {0, n_};
    hypre_ParCSRMatrix* m = hypre_ParCSRMatrixCreate(MPI_COMM_SELF, n_, n_, starts, starts, 0, row_start[n_], 0);
    hypre_ParCSRMatrixInitialize(m);
    hypre_CSRMatrix* diag = hypre_ParCSRMatrixDiag(m);
    HYPRE_Int* first = hypre_CSRMatrixI(diag);
    HYPRE_Int* columns = hypre_CSRMatrixJ(diag);
    HYPRE_Complex* values = hypre_CSRMatrixData(diag);
#pragma omp parallel for schedule(static)
    for (HYPRE_Int r = 0; r < n_; ++r) {
      const int begin = row_start[r], end = row_start[r + 1];
      first[r] = begin;
      const int* at = std::find(column + begin, column + end, r);
      int next = begin;
      if (at != column + end) {
        columns[next] = r;
        values[next++] = value[at - column];
      }
      for (int e = begin; e < end; ++e)
        if (column + e != at) {
          columns[next] = column[e];
          values[next++] = value[e];
        }
    }
    first[n_] = row_start[n_];
    hypre_ParCSRMatrixSetNumNonzeros(m);
    hypre_ParCSRMatrixSetDNumNonzeros(m);
    current_ = m;
  }

  void create_solvers() {
    HYPRE_BoomerAMGCreate(&amg_);
    HYPRE_BoomerAMGSetMaxIter(amg_, 1);  // one V-cycle per CG iteration
    HYPRE_BoomerAMGSetTol(amg_, 0.0);
    HYPRE_BoomerAMGSetCoarsenType(amg_, 10);  // HMIS with extended+i interpolation: cheap setup
    HYPRE_BoomerAMGSetInterpType(amg_, 6);
    HYPRE_BoomerAMGSetPMaxElmts(amg_, 4);
    HYPRE_BoomerAMGSetRelaxType(amg_, 8);     // l1-symmetric Gauss-Seidel keeps the cycle SPD for CG
    HYPRE_BoomerAMGSetStrongThreshold(amg_, 0.25);
    if (settings_.unknowns_per_particle == 1) {
      // The PPE: l1 Gauss-Seidel forward on the way down and backward on the way up, the cycle
      // still symmetric, at half the symmetric sweep's work on each level: 7.4 PCG iterations a
      // step against 5.8, 7 % less time a step on the peers' dam break (docs/benchmarks.md,
      // "Issue 25, first steps"). Aggressive coarsening, a larger strength threshold and fewer
      // interpolation entries each cost more than they saved there.
      HYPRE_BoomerAMGSetCycleRelaxType(amg_, 13, 1);
      HYPRE_BoomerAMGSetCycleRelaxType(amg_, 14, 2);
    } else {
      // The viscous system: one level of aggressive coarsening, PMIS. A sparser hierarchy, cheaper
      // to build and to cycle, for a few more CG iterations: faster for the viscous system at every
      // casting resolution measured, slower for the PPE at every size, which keeps HMIS
      // (docs/benchmarks.md, "Aggressive coarsening for the viscous system").
      HYPRE_BoomerAMGSetAggNumLevels(amg_, 1);
      HYPRE_BoomerAMGSetCoarsenType(amg_, 8);
    }
    HYPRE_BoomerAMGSetPrintLevel(amg_, 0);
    HYPRE_ParCSRPCGCreate(MPI_COMM_SELF, &pcg_);
    HYPRE_PCGSetTol(pcg_, settings_.tolerance);
    HYPRE_PCGSetMaxIter(pcg_, settings_.max_iterations);
    HYPRE_PCGSetTwoNorm(pcg_, 1);  // |r| / |b|, the measure of the other solvers
    HYPRE_PCGSetPrecond(pcg_, reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSolve),
                        reinterpret_cast<HYPRE_PtrToSolverFcn>(keep_hierarchy), amg_);
  }

  // Builds the hierarchy for the current matrix and makes it the one kept.
  void set_up_multigrid() {
    set(b_, Eigen::VectorXd::Zero(n_));
    set(x_, Eigen::VectorXd::Zero(n_));
    HYPRE_BoomerAMGSetup(amg_, current_, vector(b_), vector(x_));
    HYPRE_ParCSRPCGSetup(pcg_, current_, vector(b_), vector(x_));
    if (built_for_ != current_) destroy_matrix(built_for_);
    built_for_ = current_;
    fresh_iterations_.clear();
    extra_iterations_ = 0;
    stale_ = false;
  }

  SolveReport pcg_solve(const Eigen::VectorXd& b, Eigen::VectorXd& x, int max_iterations) {
    HYPRE_PCGSetTol(pcg_, tolerance_);
    HYPRE_PCGSetMaxIter(pcg_, max_iterations);
    set(b_, b);
    set(x_, x);  // warm start
    HYPRE_ParCSRPCGSolve(pcg_, current_, vector(b_), vector(x_));
    HYPRE_ClearAllErrors();  // not converging within max_iterations is reported below, not by hypre
    HYPRE_Int iterations = 0;
    HYPRE_PCGGetNumIterations(pcg_, &iterations);
    HYPRE_IJVectorGetValues(x_, static_cast<HYPRE_Int>(n_), rows_.data(), x.data());
    SolveReport report;
    report.iterations = iterations;
    report.residual = relative_residual(*matrix_, b, x);
    report.converged = std::isfinite(report.residual) && report.residual <= 10.0 * tolerance_;
    return report;
  }

  static HYPRE_Int keep_hierarchy(HYPRE_Solver, HYPRE_ParCSRMatrix, HYPRE_ParVector, HYPRE_ParVector) { return 0; }

  HYPRE_IJVector make_vector() const {
    HYPRE_IJVector v;
    HYPRE_IJVectorCreate(MPI_COMM_SELF, 0, n_ - 1, &v);
    HYPRE_IJVectorSetObjectType(v, HYPRE_PARCSR);
    HYPRE_IJVectorInitialize(v);
    return v;
  }
  void set(HYPRE_IJVector v, const Eigen::VectorXd& values) {
    HYPRE_IJVectorSetValues(v, static_cast<HYPRE_Int>(n_), rows_.data(), values.data());
    HYPRE_IJVectorAssemble(v);
  }
  static HYPRE_ParVector vector(HYPRE_IJVector v) {
    HYPRE_ParVector p;
    HYPRE_IJVectorGetObject(v, reinterpret_cast<void**>(&p));
    return p;
  }
  static void destroy_matrix(HYPRE_ParCSRMatrix& m) {
    if (m) HYPRE_ParCSRMatrixDestroy(m);
    m = nullptr;
  }
  void destroy_solvers() {
    if (pcg_) HYPRE_ParCSRPCGDestroy(pcg_);
    if (amg_) HYPRE_BoomerAMGDestroy(amg_);
    pcg_ = amg_ = nullptr;
  }
  void destroy_vectors() {
    if (b_) HYPRE_IJVectorDestroy(b_);
    if (x_) HYPRE_IJVectorDestroy(x_);
    b_ = x_ = nullptr;
  }

  LinearSolverSettings settings_;
  double tolerance_ = 0.0;  // of the solve under way (solve_to)
  const SparseMatrix* matrix_ = nullptr;
  HYPRE_BigInt n_ = 0;
  std::vector<HYPRE_BigInt> rows_;
  Eigen::VectorXd guess_;  // a kept-hierarchy solve's start, for its repeat after a rebuild
  HYPRE_ParCSRMatrix current_ = nullptr;    // the current matrix, CG's operator
  HYPRE_ParCSRMatrix built_for_ = nullptr;  // the matrix the kept hierarchy was built for
  HYPRE_IJVector b_ = nullptr, x_ = nullptr;
  HYPRE_Solver amg_ = nullptr, pcg_ = nullptr;
  static constexpr int setup_cost_iterations = 10;  // a build's cost in PCG iterations (above)
  std::vector<int> fresh_iterations_;  // of the solves after the last build, in order
  int solve_index_ = 0;                // solves since the last compute
  bool built_for_this_matrix_ = false;
  int extra_iterations_ = 0;           // taken with the kept hierarchy beyond fresh_iterations_
  bool stale_ = false;
};

// The kept hierarchy's matrix as hypre holds it (each row's diagonal first, then the others in
// the order they were given): loaded again in that order, it assembles to the same matrix, whose
// set-up (deterministic on one process) builds the same hierarchy.
KeptPreconditioner HypreAmgPcgSolver::kept_preconditioner() const {
  KeptPreconditioner kept;
  if (!built_for_ || stale_) return kept;  // a stale hierarchy is rebuilt at the next compute anyway
  HYPRE_ParCSRMatrix built_for = built_for_;
  kept.row_start.reserve(n_ + 1);
  kept.row_start.push_back(0);
  for (HYPRE_BigInt r = 0; r < n_; ++r) {
    HYPRE_Int size = 0;
    HYPRE_BigInt* columns = nullptr;
    HYPRE_Complex* values = nullptr;
    HYPRE_ParCSRMatrixGetRow(built_for, r, &size, &columns, &values);
    kept.column.insert(kept.column.end(), columns, columns + size);
    kept.value.insert(kept.value.end(), values, values + size);
    HYPRE_ParCSRMatrixRestoreRow(built_for, r, &size, &columns, &values);
    kept.row_start.push_back(static_cast<int>(kept.column.size()));
  }
  kept.fresh_iterations = fresh_iterations_;
  kept.extra_iterations = extra_iterations_;
  return kept;
}

void HypreAmgPcgSolver::restore_preconditioner(const KeptPreconditioner& kept) {
  if (kept.empty()) return;
  destroy_solvers();
  if (current_ != built_for_) destroy_matrix(current_);
  destroy_matrix(built_for_);
  current_ = nullptr;
  destroy_vectors();
  n_ = kept.rows();
  make_vectors();
  load_matrix(kept.row_start.data(), kept.column.data(), kept.value.data());
  create_solvers();
  set_up_multigrid();
  fresh_iterations_ = kept.fresh_iterations;
  extra_iterations_ = kept.extra_iterations;
  stale_ = false;  // only a hierarchy still in use is kept
}

}  // namespace

std::unique_ptr<LinearSolver> make_amg_pcg_solver(const LinearSolverSettings& settings) {
  return std::make_unique<HypreAmgPcgSolver>(settings);
}

void start_solver_libraries() { start_hypre(); }

}  // namespace fibresph
