#include "sim/viscosity.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

namespace fibresph {

template <int D>
ViscousPredictor<D>::ViscousPredictor(const SimulationSettings<D>& settings)
    : settings_(settings), explicit_(settings.viscosity_scheme == ViscosityScheme::explicit_),
      stress_form_(settings.stress_form_weight > 0.0 && !settings.rheology.is_newtonian()),
      laplacian_(Kernel<D>(settings.kernel, settings.h()), settings.r0) {
  exact_yield_ = make_exact_yield<D>(settings);
  // An exact-yield step takes one constant viscosity for every pair.
  if (!settings.rheology.is_newtonian() && !exact_yield_) pair_mean_ = make_pair_mean<D>(settings.pair_mean);
  if (exact_yield_) {
    explicit_ = false;
    stress_form_ = false;  // the formulation carries the yield stress itself
  }
  if (settings.viscosity_scheme != ViscosityScheme::explicit_ || exact_yield_) {
    LinearSolverSettings solver = settings.viscosity_solver;
    solver.unknowns_per_particle = D;
    solver_ = make_linear_solver(solver);
  }
}

template <int D>
void ViscousPredictor<D>::update_pair_viscosities(const StepContext<D>& step, const LaggedStrain<D>& strain) {
  if (!pair_mean_) return;  // Newtonian: mu_ab = mu_a
  const auto& particles = step.particles;
  const auto& neighbours = step.neighbours;
  const int n = particles.fluid_count;
  pair_viscosity_.resize(n > 0 ? neighbours.end(n - 1) : 0);
  const PairMeanInput<D> in{particles, neighbours, strain.velocity, strain.gradient, settings_.rheology};
  // One call per thread, on its contiguous block of particles (whose pairs are contiguous too).
#pragma omp parallel
  {
    const int threads = omp_get_num_threads(), t = omp_get_thread_num();
    const int first = static_cast<int>(static_cast<long>(n) * t / threads), last = static_cast<int>(static_cast<long>(n) * (t + 1) / threads);
    if (first < last) {
      pair_mean_->viscosities(in, first, last, pair_viscosity_.data() + neighbours.begin(first));
      for (int a = first; a < last; ++a)
        for (int p = neighbours.begin(a); p < neighbours.end(a); ++p)
          if (neighbours.neighbour(p) >= n) pair_viscosity_[p] = particles.effective_viscosity[a];  // a wall ghost has a's viscosity
    }
  }
}

template <int D>
double ViscousPredictor<D>::pair_coefficient(const ParticleSet<D>& particles, const NeighbourList<D>& neighbours, int a,
                                             int p, int b) const {
  const double mu_ab = constant_viscosity_ > 0.0 ? constant_viscosity_
                       : pair_mean_            ? pair_viscosity_[p]
                                               : particles.effective_viscosity[a];
  return particles.mass[b] * mu_ab / (particles.density[a] * particles.density[b]) * laplacian_.weight(neighbours, p);
}

template <int D>
void ViscousPredictor<D>::stress_form_correction(const StepContext<D>& step, const LaggedStrain<D>& strain) {
  const auto& particles = step.particles;
  const auto& neighbours = step.neighbours;
  const int n = particles.fluid_count;
  const auto& u = strain.velocity;
  const auto& g = strain.gradient;
  const double w = settings_.stress_form_weight;
  stress_.resize(n);
  full_support_.resize(n);
  stress_correction_.setZero(D, n);
#pragma omp parallel for schedule(static)
  for (int a = 0; a < n; ++a) {
    stress_[a] = particles.effective_viscosity[a] * (g[a] + g[a].transpose());
    bool full = !particles.free_surface[a];
    for (int p = neighbours.begin(a); p < neighbours.end(a) && full; ++p) {
      const int b = neighbours.neighbour(p);
      full = b < n && !particles.free_surface[b];
    }
    full_support_[a] = full;
  }
  // Only where a and all its neighbours have full supports: a gradient from a truncated support
  // (wall ghosts, free surface) is first-order in r0, and the difference of stresses divided by
  // the spacing would turn that into an O(1) force error (docs/code-notes.md, "The stress form at
  // a truncated support").
#pragma omp parallel for schedule(static)
  for (int a = 0; a < n; ++a) {
    bool interior = full_support_[a];
    for (int p = neighbours.begin(a); p < neighbours.end(a) && interior; ++p)
      interior = full_support_[neighbours.neighbour(p)];
    if (!interior) continue;
    Vec<D> stress_divergence = Vec<D>::Zero(), morris = Vec<D>::Zero();
    for (int p = neighbours.begin(a); p < neighbours.end(a); ++p) {
      const int b = neighbours.neighbour(p);
      stress_divergence += step.volume[b] * (stress_[b] - stress_[a]) * step.correction.corrected_gradient(a, p, neighbours);
      morris -= pair_coefficient(particles, neighbours, a, p, b) * (u.col(a) - u.col(b));
    }
    stress_correction_.col(a) = w * (stress_divergence / particles.density[a] - morris);
  }
}

template <int D>
void ViscousPredictor<D>::explicit_step(const StepContext<D>& step, VecArray<D>& u_star) const {
  const auto& particles = step.particles;
  const auto& neighbours = step.neighbours;
  const auto& walls = step.walls;
  const double dt = step.dt;
  const int n = particles.fluid_count;
#pragma omp parallel for schedule(static)
  for (int a = 0; a < n; ++a) {
    const Vec<D> ua = particles.velocity.col(a);
    Vec<D> acceleration = body_acceleration(particles, a);
    for (int p = neighbours.begin(a); p < neighbours.end(a); ++p) {
      const int b = neighbours.neighbour(p);
      const Vec<D> du = b < n ? Vec<D>(ua - particles.velocity.col(b))
                              : walls.viscous_difference(b, neighbours.r(p), a, ua);
      acceleration -= pair_coefficient(particles, neighbours, a, p, b) * du;
    }
    if (stress_form_) acceleration += stress_correction_.col(a);
    u_star.col(a) = ua + dt * acceleration;
  }
}

// The implicit system, written in place as compressed rows (it is symmetric: its compressed
// columns are its rows), no triplets: D rows per fluid particle a, row D a + k holding the D
// entries of a's diagonal block and one entry -c_ab per fluid neighbour b (column D b + k: the
// operator couples a velocity component only to the same component, but for the wall ghosts'
// block). Sorted by column only where it must be.
template <int D>
void ViscousPredictor<D>::assemble(const StepContext<D>& step) {
  const auto& neighbours = step.neighbours;
  const int n = step.particles.fluid_count;
  const int unknowns = D * n;
  rhs_.resize(unknowns);
  matrix_.resize(unknowns, unknowns);
  int* row = matrix_.outerIndexPtr();
  row[0] = 0;
  // Each row's entries counted in parallel, then summed into the row starts.
#pragma omp parallel for schedule(static)
  for (int a = 0; a < n; ++a) {
    int fluid_neighbours = 0;
    for (int p = neighbours.begin(a); p < neighbours.end(a); ++p) fluid_neighbours += neighbours.neighbour(p) < n;
    for (int k = 0; k < D; ++k) row[D * a + k + 1] = D + fluid_neighbours;
  }
  for (int r = 0; r < unknowns; ++r) row[r + 1] += row[r];
  matrix_.resizeNonZeros(row[unknowns]);
  // Eigen's sum with an exact-yield formulation's extra part (lend_solve) also needs them sorted.
  const bool sort = solver_->needs_sorted_entries() || exact_yield_;
#pragma omp parallel for schedule(static)
  for (int a = 0; a < n; ++a) {
    assemble_rows(step, a);
    if (sort)
      for (int k = 0; k < D; ++k)
        sort_entries(matrix_.innerIndexPtr(), matrix_.valuePtr(), row[D * a + k], row[D * a + k + 1]);
  }
}

// Particle a's D rows (eq. 5, implicit): each row's diagonal block first, then its neighbours in
// the neighbour list's order.
template <int D>
void ViscousPredictor<D>::assemble_rows(const StepContext<D>& step, int a) {
  const auto& particles = step.particles;
  const auto& neighbours = step.neighbours;
  const auto& walls = step.walls;
  const double dt = step.dt;
  const int n = particles.fluid_count;
  const int* row = matrix_.outerIndexPtr();
  int* column = matrix_.innerIndexPtr();
  double* value = matrix_.valuePtr();
  const double ma = particles.mass[a];
  Mat<D> diagonal = ma * Mat<D>::Identity();
  Vec<D> rhs = ma * (particles.velocity.col(a) + dt * body_acceleration(particles, a));
  if (stress_form_) rhs += ma * dt * stress_correction_.col(a);
  int t = D;  // the next neighbour entry, counted from each row's start
  for (int p = neighbours.begin(a); p < neighbours.end(a); ++p) {
    const int b = neighbours.neighbour(p);
    const double c = dt * ma * pair_coefficient(particles, neighbours, a, p, b);
    if (b < n) {
      diagonal.diagonal().array() += c;
      for (int k = 0; k < D; ++k) {
        column[row[D * a + k] + t] = D * b + k;
        value[row[D * a + k] + t] = -c;
      }
      ++t;
    } else {
      // Ghost: u_a - u_b = G (u_a - u_w), G from the wall condition (sim/walls.hpp).
      const auto& wall = walls.wall(b);
      const Mat<D> ghost = walls.ghost_matrix(b, neighbours.r(p), a, particles.velocity.col(a));
      diagonal += c * ghost;
      rhs += c * ghost * wall.velocity;
    }
  }
  for (int i = 0; i < D; ++i)
    for (int j = 0; j < D; ++j) {
      column[row[D * a + i] + j] = D * a + j;
      value[row[D * a + i] + j] = diagonal(i, j);
    }
  rhs_.template segment<D>(D * a) = rhs;
}

template <int D>
SolveReport ViscousPredictor<D>::implicit_solve(const StepContext<D>& step, VecArray<D>& u_star) {
  const auto& particles = step.particles;
  const int n = particles.fluid_count;
  const int unknowns = D * n;
  assemble(step);
  solution_ = Eigen::Map<const Eigen::VectorXd>(particles.velocity.data(), unknowns);
  SolveReport report;
  // The unknowns are the fluid particles' velocities in particle order, the same every sweep and
  // step (particles are never reordered or removed while a scene runs).
  if (solver_->compute_same_unknowns(matrix_)) report = solver_->solve(rhs_, solution_);
  u_star.leftCols(n) = Eigen::Map<const VecArray<D>>(solution_.data(), D, n);
  return report;
}

template <int D>
ViscousSolve<D> ViscousPredictor<D>::lend_solve(const StepContext<D>& step) {
  ViscousSolve<D> lent;
  lent.prepare = [this, &step](double mu, const SparseMatrix& extra) {
    constant_viscosity_ = mu;
    assemble(step);
    constant_viscosity_ = 0.0;
    matrix_ += extra;
    solution_ = Eigen::Map<const Eigen::VectorXd>(step.particles.velocity.data(), D * step.fluid_count());
    // A fresh factorisation: the extra part changes the matrix far more than a step does.
    return factorised_ = solver_->compute(matrix_);
  };
  lent.solve = [this, &step](const Eigen::VectorXd& extra_rhs, VecArray<D>& u) {
    const int n = step.fluid_count();
    yield_rhs_ = rhs_ + extra_rhs;
    SolveReport report;
    if (factorised_) report = solver_->solve(yield_rhs_, solution_);
    u.leftCols(n) = Eigen::Map<const VecArray<D>>(solution_.data(), D, n);
    return report;
  };
  return lent;
}

template <int D>
ViscousReport ViscousPredictor<D>::predict(const StepContext<D>& step, VecArray<D>& u_star,
                                           std::vector<Mat<D>>& gradient) {
  if (exact_yield_) return exact_yield_->predict(step, lend_solve(step), u_star, gradient);
  ViscousReport report;
  auto& particles = step.particles;
  const int n = particles.fluid_count;
  u_star = particles.velocity;
  if (explicit_) {
    update_pair_viscosities(step, {particles.velocity, gradient});
    if (stress_form_) stress_form_correction(step, {particles.velocity, gradient});
    explicit_step(step, u_star);
    report.picard_sweeps = 1;
    return report;
  }
  const bool iterate = !settings_.rheology.is_newtonian() && settings_.picard_iterations > 1;
  VecArray<D> previous;
  // The pair-strain mean reads the velocity and gradient the viscosity is lagged from: u_n, then
  // u* of the previous sweep (the assembly reads u* before the solve overwrites it).
  const VecArray<D>* strain_velocity = &particles.velocity;
  for (int sweep = 0; sweep < settings_.picard_iterations; ++sweep) {
    if (iterate) previous = u_star.leftCols(n);
    update_pair_viscosities(step, {*strain_velocity, gradient});
    if (stress_form_) stress_form_correction(step, {*strain_velocity, gradient});
    const SolveReport solve = implicit_solve(step, u_star);
    report.iterations += solve.iterations;
    report.residual = solve.residual;
    report.converged = report.converged && solve.converged;
    report.picard_sweeps = sweep + 1;
    if (!iterate || !solve.converged) break;
    // Picard: viscosity from u*, then solve again unless u* has settled.
    velocity_gradient(step, u_star, gradient);
#pragma omp parallel for schedule(static)
    for (int a = 0; a < n; ++a) particles.shear_rate[a] = shear_rate(gradient[a]);
    settings_.rheology.effective_viscosities(particles.shear_rate, particles.effective_viscosity);
    strain_velocity = &u_star;
    const double scale = std::max(u_star.leftCols(n).norm(), 1e-300);
    if ((u_star.leftCols(n) - previous).norm() / scale < settings_.picard_tolerance) break;
  }
  if (keep_strain_) {
    last_strain_velocity_ = *strain_velocity;
    last_strain_gradient_ = gradient;
  }
  return report;
}

template <int D>
ViscousReport ViscousPredictor<D>::predict_again(const StepContext<D>& step, VecArray<D>& u_star,
                                                 const std::vector<Mat<D>>& gradient) {
  if (exact_yield_) {  // the same step again with the repeat's forces (no linearisation to keep)
    std::vector<Mat<D>> scratch = gradient;
    return exact_yield_->predict(step, lend_solve(step), u_star, scratch);
  }
  ViscousReport report;
  u_star = step.particles.velocity;
  if (explicit_) {
    update_pair_viscosities(step, {step.particles.velocity, gradient});
    explicit_step(step, u_star);
    report.picard_sweeps = 1;
    return report;
  }
  update_pair_viscosities(step, {last_strain_velocity_, last_strain_gradient_});
  const SolveReport solve = implicit_solve(step, u_star);
  report.iterations = solve.iterations;
  report.residual = solve.residual;
  report.converged = solve.converged;
  report.picard_sweeps = 1;
  return report;
}

template class ViscousPredictor<2>;
template class ViscousPredictor<3>;

}  // namespace fibresph
