#pragma once
// Pressure projection, paper eqs. 9-10.
//   PPE (eq. 9):  lap p_a = rho_a / dt  div u*_a,  with the Shao & Lo (2003) Laplacian
//     lap p_a = sum_b 2 V_b (p_a - p_b) (r_ab . grad_a W_ab) / (r_ab^2 + 0.01 h^2),
//   p = 0 on free-surface particles (Dirichlet), wall ghosts from WallModel (Neumann). The system
//   has a row per fluid particle, a free-surface one decoupled (its value known), so that its
//   unknowns stay the same from step to step; rows are scaled by V_a so the matrix is symmetric
//   positive definite. A group of particles with no free surface (a closed or periodic box) gets a
//   compatible right-hand side and a weak tie to its previous pressure (PressureProjection::solve).
//   Where the support is truncated (near the free surface) that Laplacian is not exact for linear
//   fields, which lifts the surface of a tank at rest. The consistent form (Fatehi & Manzari 2011)
//     lap p_a = sum_b c_ab (p_a - p_b - r_ab . grad p_a),  c_ab = 2 V_b (-r_ab . grad_a W_ab) / (r^2 + eps^2)
//   adds -s_a . grad p_a, s_a = sum_b c_ab r_ab (zero in a full, symmetric support). It is applied
//   as a deferred correction with grad p_a from the previous sweep, so the matrix stays the SPD
//   Shao & Lo matrix (factorised once per step) and the sweeps converge to the consistent solution.
//   Corrector (eq. 10): u = u* - dt / rho grad p, with the symmetric gradient of Cummins & Rudman
//   (1999) by default, or the kernel-corrected one (settings.pressure_gradient). The deferred
//   correction above always uses the kernel-corrected gradient: it must be exact for linear fields.
#include <algorithm>
#include <memory>
#include <vector>

#include "sim/kinematics.hpp"
#include "sim/laplacian_stencil.hpp"
#include "sim/linear_solver.hpp"
#include "sim/neighbours.hpp"
#include "sim/settings.hpp"
#include "sim/step_context.hpp"
#include "sim/volume_correction.hpp"

namespace fibresph {

struct PressureReport {
  int iterations = 0;
  double residual = 0.0;
  bool converged = true;
  int unknowns = 0;
  int sweeps = 0;  // solves with the same matrix (1 + Laplacian-correction sweeps)
  double volume_drift = 0.0;  // the mix's volume by its packing, relative (VolumeCorrection)
  double assembly_seconds = 0.0;  // of the solve's wall time: the rows and the solver's set-up
};

template <int D>
class PressureProjection {
 public:
  explicit PressureProjection(const SimulationSettings<D>& settings);

  // Sets particles.pressure on fluid particles; needs particles.free_surface. With increment the
  // unknown is p_n+1 - p_n (Dirichlet -p_n on the surface), otherwise p_n+1.
  PressureReport solve(const StepContext<D>& step, const VecArray<D>& u_star, bool increment);

  // particles.velocity = u* - dt / rho grad(solved pressure) on fluid particles, and
  // particles.pressure_gradient updated to grad p_n+1.
  // Whether correct() takes the symmetric gradient (settings; the adaptive form sets it per step).
  void use_symmetric_gradient(bool symmetric) { symmetric_ = symmetric; }
  // Whether this step's solve takes the deferred Laplacian correction's sweeps (Stepper decides:
  // pressure.laplacian_correction_speed).
  void use_laplacian_correction(bool on) { laplacian_correction_ = on; }
  // The relative residual of this step's solves (Stepper decides: pressure.flow_tolerance).
  void use_tolerance(double tolerance) { tolerance_ = tolerance; }
  bool symmetric_gradient() const { return symmetric_; }

  void correct(const StepContext<D>& step, const VecArray<D>& u_star);

  // The PPE solver's kept preconditioner (part of a checkpoint; sim/linear_solver.hpp).
  KeptPreconditioner kept_preconditioner() const { return solver_->kept_preconditioner(); }
  void restore_preconditioner(const KeptPreconditioner& kept) { solver_->restore_preconditioner(kept); }
  void forget_preconditioner() { solver_->forget_preconditioner(); }

 private:
  // The steps of solve(): the free-surface particles' known values into field_; the closed groups
  // (returns the number of unknowns); the matrix and right-hand side, row by row; the solve with
  // its Laplacian-correction sweeps, which fills field_.
  void set_surface_values(const ParticleSet<D>& particles);
  int classify_groups(const ParticleSet<D>& particles, const NeighbourList<D>& neighbours);
  void assemble(const StepContext<D>& step, const VecArray<D>& u_star);
  void assemble_row(int a, const StepContext<D>& step, const VecArray<D>& u_star, int first_entry);
  void set_entry(int entry, int column, double value) {
    matrix_.innerIndexPtr()[entry] = column;
    matrix_.valuePtr()[entry] = value;
  }
  void solve_sweeps(const StepContext<D>& step, const VecArray<D>& u_star, PressureReport& report);

  // Kernel-corrected gradient of the solved field (p, or the increment) at fluid particle a.
  // hold_tension: the corrector's form for the full pressure, with tension between mix particles
  // held at zero where the mix has a free surface (tension_free); exact at rest, where p >= 0.
  Vec<D> solved_gradient(int a, const StepContext<D>& step, const VecArray<D>& u_star, bool hold_tension = false) const;

  // sum_b V_b term(owner of b's value, f_a, f_b) grad_a W_ab over a's neighbours, wall ghosts included.
  template <class PairTerm>
  Vec<D> gradient_sum(int a, const StepContext<D>& step, const VecArray<D>& u_star, PairTerm term) const;
  // grad p_a = sum_b V_b (p_a + p_b) grad_a W_ab (Cummins & Rudman 1999; settings.hpp).
  Vec<D> symmetric_gradient(int a, const StepContext<D>& step, const VecArray<D>& u_star) const;

  // Negative pressure is held at zero in the symmetric corrector where the mix has a free surface
  // (a group with a free-surface particle): such a flow cannot pull on itself, and the tension
  // the projection produces at an impact would draw particles together until they collapse
  // (docs/code-notes.md, "Tension at an impact"). A closed group's level is arbitrary, so
  // there p is used as it is.
  double tension_free(int a, double p) const {
    return settings_.clamp_tension && open_[a] ? std::max(p, 0.0) : p;
  }
  std::vector<char> open_;

  const SimulationSettings<D>& settings_;
  LaplacianStencil<D> laplacian_;
  std::unique_ptr<LinearSolver> solver_;
  VolumeCorrection<D> volume_correction_;
  bool increment_ = false;
  bool symmetric_ = false;
  // Closed groups (no free-surface particle): per row (fluid particle) its group (-1 if open or
  // on the free surface), volume and the weak tie to the previous pressure.
  void make_compatible(Eigen::VectorXd& rhs, int fluid_count);
  std::vector<int> closed_group_;
  bool laplacian_correction_ = false;
  double tolerance_;
  std::vector<int> group_;         // classify_groups' scratch, kept from step to step
  std::vector<char> group_open_;
  bool any_closed_ = false;
  Eigen::VectorXd unknown_volume_, tie_rhs_;
  std::vector<double> group_sum_, group_volume_;
  Eigen::VectorXd field_;     // the solved field per fluid particle (p, or its increment)
  SparseMatrix matrix_;
  Eigen::VectorXd rhs_, base_rhs_, solution_, previous_;
  VecArray<D> truncation_;  // s_a per row
};

}  // namespace fibresph
