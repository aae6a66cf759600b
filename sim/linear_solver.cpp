#include "sim/linear_solver.hpp"

#include <stdexcept>
#include <utility>

namespace fibresph {

namespace {
const std::vector<std::pair<std::string, LinearSolverFactory>>& registry() {
  static const std::vector<std::pair<std::string, LinearSolverFactory>> solvers = {
      {"cholmod", make_cholmod_solver},
      {"cg_ichol", make_cg_ichol_solver},
      {"cg_jacobi", make_cg_jacobi_solver},
      {"amg_pcg", make_amg_pcg_solver},
  };
  return solvers;
}
}  // namespace

std::vector<std::string> linear_solver_names() {
  std::vector<std::string> names;
  for (const auto& entry : registry()) names.push_back(entry.first);
  return names;
}

std::unique_ptr<LinearSolver> make_linear_solver(const LinearSolverSettings& settings) {
  for (const auto& entry : registry())
    if (entry.first == settings.method) return entry.second(settings);
  throw std::invalid_argument("unknown linear solver '" + settings.method + "'");
}

double relative_residual(const SparseMatrix& a, const Eigen::VectorXd& b, const Eigen::VectorXd& x) {
  const double bn = b.norm();
  const double rn = (a * x - b).norm();
  return bn > 0.0 ? rn / bn : rn;
}

}  // namespace fibresph
