#include "sim/pressure.hpp"

#include "sim/enclosed_voids.hpp"
#include "sim/fluid_groups.hpp"

#include <omp.h>

#include <algorithm>
#include <limits>

namespace fibresph {

template <int D>
PressureProjection<D>::PressureProjection(const SimulationSettings<D>& settings)
    : settings_(settings),
      laplacian_(Kernel<D>(settings.kernel, settings.h()), settings.r0),
      solver_(make_linear_solver(settings.pressure_solver)),
      volume_correction_(Kernel<D>(settings.kernel, settings.h()), settings.r0, settings.volume_relaxation),
      symmetric_(settings.symmetric_pressure_gradient()),
      laplacian_correction_(settings.laplacian_correction),
      tolerance_(settings.pressure_solver.tolerance) {}

template <int D>
template <class PairTerm>
Vec<D> PressureProjection<D>::gradient_sum(int a, const StepContext<D>& step, const VecArray<D>& u_star,
                                           PairTerm term) const {
  const auto& neighbours = step.neighbours;
  const int n = step.fluid_count();
  const Vec<D> ua = u_star.col(a);
  const double rho = step.particles.density[a];
  const double fa = field_[a];
  Vec<D> sum = Vec<D>::Zero();
  for (int p = neighbours.begin(a); p < neighbours.end(a); ++p) {
    const int b = neighbours.neighbour(p);
    // A boundary particle's ghost value is built from a alone (WallModel), so a owns it.
    const double fb = b < n ? field_[b]
                            : fa + step.walls.pressure_difference(b, a, neighbours.r(p), ua, rho, step.dt, increment_);
    sum += step.volume[b] * term(b < n ? b : a, fa, fb) * neighbours.grad_w(p);
  }
  return sum;
}

template <int D>
Vec<D> PressureProjection<D>::solved_gradient(int a, const StepContext<D>& step, const VecArray<D>& u_star,
                                              bool hold_tension) const {
  // A wall ghost (owned by a) extrapolates a's own pressure: its difference stays linear.
  return step.correction.matrix[a] * gradient_sum(a, step, u_star, [&](int owner, double fa, double fb) {
           return !hold_tension || owner == a ? fb - fa : tension_free(owner, fb) - tension_free(a, fa);
         });
}

template <int D>
Vec<D> PressureProjection<D>::symmetric_gradient(int a, const StepContext<D>& step, const VecArray<D>& u_star) const {
  return gradient_sum(a, step, u_star, [&](int owner, double fa, double fb) {
    return tension_free(a, fa) + tension_free(owner, fb);
  });
}

template <int D>
PressureReport PressureProjection<D>::solve(const StepContext<D>& step, const VecArray<D>& u_star, bool increment) {
  auto& particles = step.particles;
  const auto& volume = step.volume;
  PressureReport report;
  const double start = omp_get_wtime();
  increment_ = increment;
  const int n = particles.fluid_count;
  set_surface_values(particles);
  volume_correction_.measure(particles, step.neighbours, volume);
  report.volume_drift = volume_correction_.volume_drift(volume, n);
  report.unknowns = classify_groups(particles, step.neighbours);
  assemble(step, u_star);
  if (report.unknowns > 0 && !solver_->compute_same_unknowns(matrix_)) {
    report.converged = false;
    report.residual = std::numeric_limits<double>::quiet_NaN();
    return report;
  }
  report.assembly_seconds = omp_get_wtime() - start;
  solve_sweeps(step, u_star, report);
#pragma omp parallel for schedule(static)
  for (int a = 0; a < n; ++a) particles.pressure[a] = increment ? particles.pressure[a] + field_[a] : field_[a];
  return report;
}

template <int D>
void PressureProjection<D>::set_surface_values(const ParticleSet<D>& particles) {
  const int n = particles.fluid_count;
  field_.resize(n);
  // A free-surface particle's value: 0 on the open surface, its pocket's pressure on an enclosed
  // one (sim/enclosed_voids.hpp).
  for (int a = 0; a < n; ++a) {
    const double known = particles.surface_pressure.size() == n ? particles.surface_pressure[a] : 0.0;
    field_[a] = particles.free_surface[a] ? (increment_ ? known - particles.pressure[a] : known) : 0.0;
  }
}

template <int D>
int PressureProjection<D>::classify_groups(const ParticleSet<D>& particles, const NeighbourList<D>& neighbours) {
  // A group of fluid particles with no free-surface particle among them (a channel, a tank with a
  // lid, a drop squeezed against a wall) is a pure Neumann problem: singular, and solvable only if
  // its right-hand side sums to zero, which the discrete one does not quite (the kernel-corrected
  // divergence is not conservative, and the deferred-correction sweeps add to it). Pinning one
  // particle would pour that mismatch into it as a point source, which grows into a wave along the
  // wall next to the pin (docs/code-notes.md, "Closed groups"). So each
  // closed group's right-hand side is made compatible (its volume-weighted mean removed, every
  // sweep), and a weak tie to the previous pressure, 1e-6 of the diagonal, fixes its level at the
  // old mean without a point source. Groups come from union-find over fluid pairs.
  const int n = particles.fluid_count;
  connected_groups(neighbours, n, group_, [](int) { return true; });
  group_open_.assign(n, 0);
  for (int a = 0; a < n; ++a)
    if (particles.free_surface[a]) group_open_[group_[a]] = 1;
  open_.resize(n);
  int interior = 0;
  closed_group_.resize(n);
  for (int a = 0; a < n; ++a) {
    open_[a] = group_open_[group_[a]];
    closed_group_[a] = particles.free_surface[a] || open_[a] ? -1 : group_[a];
    interior += !particles.free_surface[a];
  }
  any_closed_ = std::any_of(closed_group_.begin(), closed_group_.end(), [](int g) { return g >= 0; });
  return interior;
}

template <int D>
void PressureProjection<D>::assemble(const StepContext<D>& step, const VecArray<D>& u_star) {
  // One row per fluid particle, in particle order, so that a solver may keep its preconditioner
  // from step to step (LinearSolver::compute_same_unknowns). A free-surface particle's row is
  // decoupled, d p_a = 0 with d the row's Laplacian diagonal: its value is known (field_), its
  // column moves to the neighbours' right-hand sides, and with a zero right-hand side and a zero
  // start it contributes nothing to the residual, so CG takes the steps it took on the interior
  // unknowns alone.
  const auto& neighbours = step.neighbours;
  const int n = step.fluid_count();
  const auto& dirichlet = step.particles.free_surface;
  unknown_volume_.resize(n);
  tie_rhs_.setZero(n);
  // The matrix is written in place, row by row: it is symmetric, so its compressed columns are
  // its rows, and each row's entries are the diagonal and the unknown neighbours.
  matrix_.resize(n, n);
  int* start = matrix_.outerIndexPtr();
  start[0] = 0;
  // Each row's entries counted in parallel, then summed into the row starts.
#pragma omp parallel for schedule(static)
  for (int a = 0; a < n; ++a) {
    int entries = 1;
    if (!dirichlet[a])
      for (int p = neighbours.begin(a); p < neighbours.end(a); ++p) {
        const int b = neighbours.neighbour(p);
        entries += b < n && !dirichlet[b];
      }
    start[a + 1] = entries;
  }
  for (int a = 0; a < n; ++a) start[a + 1] += start[a];
  matrix_.resizeNonZeros(start[n]);
  base_rhs_.resize(n);
  solution_.resize(n);
  truncation_.resize(D, n);
  const bool sort = solver_->needs_sorted_entries();
#pragma omp parallel for schedule(static)
  for (int a = 0; a < n; ++a) {
    assemble_row(a, step, u_star, start[a]);
    if (sort) sort_entries(matrix_.innerIndexPtr(), matrix_.valuePtr(), start[a], start[a + 1]);
  }
}

// Row a of the PPE (eq. 9): the Laplacian's entries from t on (its diagonal at t), the divergence of
// u* with the volume correction's target, the known values of free-surface neighbours and the wall
// ghosts' pressure differences on the right-hand side, and s_a = sum_b c_ab r_ab, the truncation
// vector of the deferred Laplacian correction.
template <int D>
void PressureProjection<D>::assemble_row(int a, const StepContext<D>& step, const VecArray<D>& u_star, int first_entry) {
  const auto& particles = step.particles;
  const auto& neighbours = step.neighbours;
  const auto& volume = step.volume;
  const double dt = step.dt;
  const int n = particles.fluid_count;
  const auto& dirichlet = particles.free_surface;
  const int diagonal_entry = first_entry;
  int t = first_entry + 1;
  const Vec<D> ua = u_star.col(a);
  const double rho = particles.density[a];
  double diagonal = 0.0, rhs = 0.0, divergence = 0.0;
  Vec<D> truncation = Vec<D>::Zero();
  for (int p = neighbours.begin(a); p < neighbours.end(a); ++p) {
    const int b = neighbours.neighbour(p);
    const double c = volume[a] * volume[b] * laplacian_.weight(neighbours, p);
    if (b < n) diagonal += c;
    if (dirichlet[a]) continue;
    truncation += c * neighbours.r(p);
    if (b < n) {
      // Boundary neighbours carry a's own u* in the divergence: their share is the Neumann term.
      divergence += volume[b] * (u_star.col(b) - ua).dot(step.correction.corrected_gradient(a, p, neighbours));
      if (!dirichlet[b])
        set_entry(t++, b, -c);
      else
        rhs += c * field_[b];  // known Dirichlet value
    } else {
      rhs += c * step.walls.pressure_difference(b, a, neighbours.r(p), ua, rho, dt, increment_);
    }
  }
  unknown_volume_[a] = volume[a];
  truncation_.col(a) = truncation;
  if (dirichlet[a]) {
    base_rhs_[a] = 0.0;
    solution_[a] = 0.0;
    set_entry(diagonal_entry, a, diagonal > 0.0 ? diagonal : 1.0);
    return;
  }
  base_rhs_[a] = rhs - volume[a] * rho / dt * (divergence - volume_correction_.target_divergence(a, dt));
  if (closed_group_[a] >= 0) {
    const double tie = 1e-6 * diagonal;
    diagonal += tie;
    tie_rhs_[a] = tie * (increment_ ? 0.0 : particles.pressure[a]);
  }
  set_entry(diagonal_entry, a, diagonal);
  solution_[a] = increment_ ? 0.0 : particles.pressure[a];
}

// The solve, and the deferred Laplacian correction's sweeps with the same matrix: each sweep's
// right-hand side adds s_a . grad p_a of the previous sweep's solution, until it changes by less
// than pressure.laplacian_tolerance.
template <int D>
void PressureProjection<D>::solve_sweeps(const StepContext<D>& step, const VecArray<D>& u_star, PressureReport& report) {
  const int n = step.fluid_count();
  const auto& dirichlet = step.particles.free_surface;
  rhs_ = base_rhs_;
  const int sweeps = report.unknowns == 0 ? 0 : laplacian_correction_ ? 1 + settings_.laplacian_sweeps : 1;
  for (int sweep = 0; sweep < sweeps; ++sweep) {
    if (sweep > 0) {
#pragma omp parallel for schedule(static)
      for (int a = 0; a < n; ++a) {
        if (dirichlet[a]) continue;
        rhs_[a] = base_rhs_[a] + truncation_.col(a).dot(solved_gradient(a, step, u_star));
      }
      previous_ = solution_;
    }
    if (any_closed_) make_compatible(rhs_, n);
    const SolveReport solve = solver_->solve_to(rhs_, solution_, tolerance_);
    report.iterations += solve.iterations;
    report.residual = solve.residual;
    report.converged = solve.converged;
    report.sweeps = sweep + 1;
#pragma omp parallel for schedule(static)
    for (int a = 0; a < n; ++a)
      if (!dirichlet[a]) field_[a] = solution_[a];
    if (!solve.converged) break;
    if (sweep > 0) {
      const double scale = std::max(solution_.cwiseAbs().maxCoeff(), 1e-300);
      if ((solution_ - previous_).cwiseAbs().maxCoeff() <= settings_.laplacian_tolerance * scale) break;
    }
  }
}

template <int D>
void PressureProjection<D>::make_compatible(Eigen::VectorXd& rhs, int fluid_count) {
  group_sum_.assign(fluid_count, 0.0);
  group_volume_.assign(fluid_count, 0.0);
  const int unknowns = static_cast<int>(rhs.size());
  for (int row = 0; row < unknowns; ++row) {
    const int g = closed_group_[row];
    if (g < 0) continue;
    group_sum_[g] += rhs[row];
    group_volume_[g] += unknown_volume_[row];
  }
  for (int row = 0; row < unknowns; ++row) {
    const int g = closed_group_[row];
    if (g >= 0) rhs[row] += tie_rhs_[row] - unknown_volume_[row] * group_sum_[g] / group_volume_[g];
  }
}

template <int D>
void PressureProjection<D>::correct(const StepContext<D>& step, const VecArray<D>& u_star) {
  auto& particles = step.particles;
  const auto& neighbours = step.neighbours;
  const double dt = step.dt;
  const int n = particles.fluid_count;
  VecArray<D> gradient(D, n);
  // The incremental scheme always takes the corrected form: it accumulates grad p step after
  // step, and only an exact gradient leaves a fluid at rest exactly at rest.
  const bool symmetric = symmetric_;
#pragma omp parallel for schedule(static)
  for (int a = 0; a < n; ++a)
    gradient.col(a) = symmetric ? symmetric_gradient(a, step, u_star) : solved_gradient(a, step, u_star, !increment_);
#pragma omp parallel for schedule(static)
  for (int a = 0; a < n; ++a)
    particles.velocity.col(a) = u_star.col(a) - dt / particles.density[a] * gradient.col(a);
  if (!increment_) {
    particles.pressure_gradient = gradient;
    return;
  }
  // grad p_n+1 for the next predictor: the gradient the projections applied, accumulated. A particle
  // with no fluid neighbour (a splash) feels no pressure and carries none.
#pragma omp parallel for schedule(static)
  for (int a = 0; a < n; ++a) {
    bool connected = false;
    for (int p = neighbours.begin(a); p < neighbours.end(a) && !connected; ++p) connected = neighbours.neighbour(p) < n;
    gradient.col(a) = connected ? Vec<D>(gradient.col(a) + particles.pressure_gradient.col(a)) : Vec<D>::Zero();
  }
  particles.pressure_gradient = gradient;
}

template class PressureProjection<2>;
template class PressureProjection<3>;

}  // namespace fibresph
