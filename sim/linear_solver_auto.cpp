// "auto": incomplete-Cholesky CG for small systems, hypre's AMG-PCG from a size on, chosen at
// each compute by the matrix's rows, so that a casting whose mix grows as it pours changes over
// once it is large enough. IC-CG's iterations grow as N^0.4 and its cost per step as N^1.4-1.8,
// while AMG-PCG's stay near constant but its set-up costs about ten V-cycles: on the PPE of the
// peers' dam break AMG-PCG took 30 iterations a step against IC-CG's 96 at 961 unknowns and was
// faster, and on the 422-particle casting IC-CG was (docs/benchmarks.md, the session-8 tables and
// "Issue 25, first steps").
#include "sim/linear_solver.hpp"

namespace fibresph {

namespace {

class SizeChosenSolver final : public LinearSolver {
 public:
  explicit SizeChosenSolver(const LinearSolverSettings& settings) : settings_(settings) {}

  bool compute(const SparseMatrix& a) override {
    active_ = &solver_for(a.rows());
    return active_->compute(a);
  }
  bool compute_same_unknowns(const SparseMatrix& a) override {
    LinearSolver* before = active_;
    active_ = &solver_for(a.rows());
    return active_ == before ? active_->compute_same_unknowns(a) : active_->compute(a);
  }
  bool needs_sorted_entries(long rows) const override { return solver_for(rows).needs_sorted_entries(rows); }
  SolveReport solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) override {
    return active_ ? active_->solve(b, x) : SolveReport{};
  }

 private:
  static constexpr int multigrid_from = 1000;  // rows

  LinearSolver& solver_for(long rows) const {
    auto& slot = rows < multigrid_from ? small_ : large_;
    if (!slot) {
      LinearSolverSettings settings = settings_;
      settings.method = rows < multigrid_from ? "cg_ichol" : "amg_pcg";
      slot = make_linear_solver(settings);
    }
    return *slot;
  }

  LinearSolverSettings settings_;
  mutable std::unique_ptr<LinearSolver> small_, large_;  // made on first use
  LinearSolver* active_ = nullptr;
};

}  // namespace

std::unique_ptr<LinearSolver> make_auto_solver(const LinearSolverSettings& settings) {
  return std::make_unique<SizeChosenSolver>(settings);
}

}  // namespace fibresph
