// Conjugate gradients preconditioned by one V-cycle of hypre's BoomerAMG (algebraic multigrid):
// the iteration count stays near constant as N grows, so the PPE cost grows like N
// (TOOLCHAIN.md: 14-15 iterations from 4e3 to 1e6 unknowns). hypre is built on MPI; fibresph runs
// it on one process (MPI_COMM_SELF), initialising MPI on first use.
#include <mpi.h>

#include <HYPRE.h>
#include <HYPRE_IJ_mv.h>
#include <HYPRE_parcsr_ls.h>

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

class HypreAmgPcgSolver final : public LinearSolver {
 public:
  explicit HypreAmgPcgSolver(const LinearSolverSettings& settings) : settings_(settings) { start_hypre(); }
  ~HypreAmgPcgSolver() override { release(); }

  bool compute(const SparseMatrix& a) override {
    release();
    matrix_ = &a;
    n_ = static_cast<HYPRE_BigInt>(a.rows());
    if (n_ == 0) return true;
    // The matrix is symmetric: its compressed columns are its rows.
    HYPRE_IJMatrixCreate(MPI_COMM_SELF, 0, n_ - 1, 0, n_ - 1, &ij_matrix_);
    HYPRE_IJMatrixSetObjectType(ij_matrix_, HYPRE_PARCSR);
    std::vector<HYPRE_Int> sizes(n_);
    for (HYPRE_BigInt r = 0; r < n_; ++r) sizes[r] = a.outerIndexPtr()[r + 1] - a.outerIndexPtr()[r];
    HYPRE_IJMatrixSetRowSizes(ij_matrix_, sizes.data());
    HYPRE_IJMatrixInitialize(ij_matrix_);
    rows_.resize(n_);
    for (HYPRE_BigInt r = 0; r < n_; ++r) rows_[r] = r;
    columns_.assign(a.innerIndexPtr(), a.innerIndexPtr() + a.nonZeros());
    HYPRE_IJMatrixSetValues(ij_matrix_, static_cast<HYPRE_Int>(n_), sizes.data(), rows_.data(), columns_.data(),
                            a.valuePtr());
    HYPRE_IJMatrixAssemble(ij_matrix_);
    HYPRE_IJMatrixGetObject(ij_matrix_, reinterpret_cast<void**>(&parcsr_));
    b_ = make_vector();
    x_ = make_vector();

    HYPRE_BoomerAMGCreate(&amg_);
    HYPRE_BoomerAMGSetMaxIter(amg_, 1);  // one V-cycle per CG iteration
    HYPRE_BoomerAMGSetTol(amg_, 0.0);
    HYPRE_BoomerAMGSetCoarsenType(amg_, 10);  // HMIS with extended+i interpolation: cheap setup
    HYPRE_BoomerAMGSetInterpType(amg_, 6);
    HYPRE_BoomerAMGSetPMaxElmts(amg_, 4);
    HYPRE_BoomerAMGSetRelaxType(amg_, 8);     // l1-symmetric Gauss-Seidel keeps the cycle SPD for CG
    HYPRE_BoomerAMGSetStrongThreshold(amg_, 0.25);
    HYPRE_BoomerAMGSetPrintLevel(amg_, 0);
    HYPRE_ParCSRPCGCreate(MPI_COMM_SELF, &pcg_);
    HYPRE_PCGSetTol(pcg_, settings_.tolerance);
    HYPRE_PCGSetMaxIter(pcg_, settings_.max_iterations);
    HYPRE_PCGSetTwoNorm(pcg_, 1);  // |r| / |b|, the measure of the other solvers
    HYPRE_PCGSetPrecond(pcg_, reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSolve),
                        reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSetup), amg_);
    set(b_, Eigen::VectorXd::Zero(n_));
    set(x_, Eigen::VectorXd::Zero(n_));
    HYPRE_ParCSRPCGSetup(pcg_, parcsr_, vector(b_), vector(x_));
    return true;
  }

  SolveReport solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) override {
    SolveReport report;
    if (n_ == 0) {
      report.converged = true;
      return report;
    }
    if (x.size() != b.size()) x = Eigen::VectorXd::Zero(b.size());
    set(b_, b);
    set(x_, x);  // warm start
    HYPRE_ParCSRPCGSolve(pcg_, parcsr_, vector(b_), vector(x_));
    HYPRE_ClearAllErrors();  // not converging within max_iterations is reported below, not by hypre
    HYPRE_Int iterations = 0;
    HYPRE_PCGGetNumIterations(pcg_, &iterations);
    HYPRE_IJVectorGetValues(x_, static_cast<HYPRE_Int>(n_), rows_.data(), x.data());
    report.iterations = iterations;
    report.residual = relative_residual(*matrix_, b, x);
    report.converged = std::isfinite(report.residual) && report.residual <= 10.0 * settings_.tolerance;
    return report;
  }

 private:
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
  void release() {
    if (pcg_) HYPRE_ParCSRPCGDestroy(pcg_);
    if (amg_) HYPRE_BoomerAMGDestroy(amg_);
    if (b_) HYPRE_IJVectorDestroy(b_);
    if (x_) HYPRE_IJVectorDestroy(x_);
    if (ij_matrix_) HYPRE_IJMatrixDestroy(ij_matrix_);
    pcg_ = amg_ = nullptr;
    b_ = x_ = nullptr;
    ij_matrix_ = nullptr;
  }

  LinearSolverSettings settings_;
  const SparseMatrix* matrix_ = nullptr;
  HYPRE_BigInt n_ = 0;
  std::vector<HYPRE_BigInt> rows_, columns_;
  HYPRE_IJMatrix ij_matrix_ = nullptr;
  HYPRE_ParCSRMatrix parcsr_ = nullptr;
  HYPRE_IJVector b_ = nullptr, x_ = nullptr;
  HYPRE_Solver amg_ = nullptr, pcg_ = nullptr;
};

}  // namespace

std::unique_ptr<LinearSolver> make_amg_pcg_solver(const LinearSolverSettings& settings) {
  return std::make_unique<HypreAmgPcgSolver>(settings);
}

}  // namespace fibresph
