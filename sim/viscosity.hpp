#pragma once
// The viscous predictor, paper eq. 5: u* = u_n + dt (g + div(tau) / rho), with the Morris et al.
// (1997) operator
//   [div(mu grad u) / rho]_a = - sum_b k_ab (u_a - u_b),
//   k_ab = m_b mu_ab w_ab / (rho_a rho_b),  w_ab the Laplacian stencil the PPE shares
//   (sim/laplacian_stencil.hpp: 2 (-r_ab . grad_a W_ab) / (r_ab^2 + 0.01 h^2), normalised),
// mu_ab from the two particles by the scene's pair mean (sim/pair_mean.hpp; default pair_strain, mu
// of the pair's own strain).
//  - explicit: the paper's scheme, stable for dt <= alpha2 r0^2 rho / mu (eq. 12);
//  - implicit: (m_a I + dt m_a K) u* = m_a (u_n + dt g), one sparse SPD solve for all components,
//    the viscosity lagged from u_n and optionally Picard-iterated on u*, so dt is limited by CFL only;
//  - auto: explicit in the steps whose dt eq. 12 does not limit, implicit in the others.
// Stress form (viscosity.stress_form_weight = w > 0, non-Newtonian scenes): Morris's operator
// takes its viscosity from a pair, so a plug particle within 2h of a yield surface, whose kernel
// gradient is smeared across the kink in the strain rate, softens the pairs of the plug's last
// rows and they shear (docs/validation.md, "Why the plug edge is off"). The stress form
//   [div tau / rho]_a = sum_b V_b (tau_b - tau_a) L_a grad_a W_ab / rho_a,  tau = mu (G + G^T),
// carries the stress, which is smooth across a yield surface, so the plug keeps its rigidity up
// to it; alone it leaves an odd-even velocity mode undamped (its two-ring stencil does not see
// it). The predictor uses (1 - w) Morris + w stress form on particles whose neighbours' supports
// hold no wall or free-surface particle (Morris's wall ghosts and truncated supports elsewhere),
// as a deferred correction w (stress form - Morris)(u_k) on the right-hand side of the same SPD
// system, from the velocity of the last Picard sweep, so at the sweeps' fixed point the blend
// holds exactly.
#include <cstdint>
#include <memory>
#include <vector>

#include "sim/body_force.hpp"
#include "sim/kinematics.hpp"
#include "sim/laplacian_stencil.hpp"
#include "sim/linear_solver.hpp"
#include "sim/neighbours.hpp"
#include "sim/pair_mean.hpp"
#include "sim/settings.hpp"
#include "sim/step_context.hpp"
#include "sim/yield_formulation.hpp"

namespace fibresph {

// The velocity and velocity gradient the viscosity is lagged from (u_n, then u* of the previous
// Picard sweep), which the pair mean and the stress form read.
template <int D>
struct LaggedStrain {
  const VecArray<D>& velocity;
  const std::vector<Mat<D>>& gradient;
};

template <int D>
class ViscousPredictor {
 public:
  explicit ViscousPredictor(const SimulationSettings<D>& settings);

  // Needs particles.effective_viscosity; for a non-Newtonian scene with Picard sweeps it updates it
  // (and gradient, shear_rate) from u*.
  ViscousReport predict(const StepContext<D>& step, VecArray<D>& u_star, std::vector<Mat<D>>& gradient);

  // The same step solved again with other body forces (a fibre constraint's repeats), with
  // the viscosity where the last predict() left it: one linear solve, no Picard sweeps, so that
  // u* depends linearly and continuously on the forces, as the per-fibre secant on the penalty
  // force needs (docs/code-notes.md, "The penalty's repeats").
  // `gradient` is the one predict() was given (an explicit step's pair means read it).
  ViscousReport predict_again(const StepContext<D>& step, VecArray<D>& u_star, const std::vector<Mat<D>>& gradient);

  // Whether predict() keeps the strain its viscosity came from, for predict_again (set by a fibre
  // constraint that solves a step again; a copy of the velocity and its gradient per step).
  void keep_strain_for_repeats(bool keep) { keep_strain_ = keep; }

  // Whether the steps from now on take the viscous term explicitly (viscosity.scheme = auto
  // decides it per step from eq. 12; time_step.hpp).
  void use_explicit(bool explicit_step) {
    explicit_ = explicit_step && settings_.viscosity_scheme != ViscosityScheme::implicit && !exact_yield_;
  }

  // The implicit system's solver's kept preconditioner (part of a checkpoint; sim/linear_solver.hpp).
  KeptPreconditioner kept_preconditioner() const { return solver_ ? solver_->kept_preconditioner() : KeptPreconditioner{}; }
  void restore_preconditioner(const KeptPreconditioner& kept) {
    if (solver_) solver_->restore_preconditioner(kept);
  }
  void forget_preconditioner() {
    if (solver_) solver_->forget_preconditioner();
  }

 private:
  Vec<D> body_acceleration(const ParticleSet<D>& particles, int a) const {
    return fibresph::body_acceleration(settings_, particles, a);
  }
  // mu_ab of every pair, in neighbour-list order, by the scene's pair mean from the velocity and
  // gradient the viscosity is lagged from (a wall ghost: mu_a); once per sweep, before the
  // operator is applied or assembled. A Newtonian mix needs none: its mu_ab is mu_a.
  void update_pair_viscosities(const StepContext<D>& step, const LaggedStrain<D>& strain);
  // k_ab of the operator above, for pair p (a, b).
  double pair_coefficient(const ParticleSet<D>& particles, const NeighbourList<D>& neighbours, int a,
                          int p, int b) const;
  void stress_form_correction(const StepContext<D>& step, const LaggedStrain<D>& strain);
  // Both apply the operator with the pair viscosities and the stress-form correction of the sweep.
  void explicit_step(const StepContext<D>& step, VecArray<D>& u_star) const;
  SolveReport implicit_solve(const StepContext<D>& step, VecArray<D>& u_star);
  // The implicit system's matrix and right-hand side (without an exact-yield force), into matrix_ and rhs_.
  void assemble(const StepContext<D>& step);
  void assemble_rows(const StepContext<D>& step, int a);  // particle a's D rows of it
  // What an exact-yield formulation borrows: this system at a constant viscosity (ViscousSolve).
  ViscousSolve<D> lend_solve(const StepContext<D>& step);

  const SimulationSettings<D>& settings_;
  std::unique_ptr<ExactYield<D>> exact_yield_;  // none for the regularised law
  double constant_viscosity_ = 0.0;              // > 0: every pair's mu_ab (an exact-yield step)
  bool explicit_;
  std::unique_ptr<PairMean<D>> pair_mean_;  // none for a Newtonian mix
  std::vector<double> pair_viscosity_;      // mu_ab per pair (update_pair_viscosities)
  // The strain the last implicit predict() lagged its viscosity from, for predict_again().
  VecArray<D> last_strain_velocity_;
  std::vector<Mat<D>> last_strain_gradient_;
  bool keep_strain_ = false;
  bool stress_form_;
  std::vector<Mat<D>> stress_;     // tau_a at the sweep's velocity (fluid particles)
  std::vector<std::uint8_t> full_support_;  // no wall or free-surface particle among a's neighbours
  VecArray<D> stress_correction_;  // w (stress form - Morris) as an acceleration, zero off the interior
  LaplacianStencil<D> laplacian_;
  std::unique_ptr<LinearSolver> solver_;
  SparseMatrix matrix_;
  Eigen::VectorXd rhs_, solution_, yield_rhs_;
  bool factorised_ = false;  // the lent system's factorisation succeeded
};

}  // namespace fibresph
