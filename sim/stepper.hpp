#pragma once
// One projection step, in the order of the paper's section 2.2:
//   neighbours -> kernel correction, free surface -> rheology (mu from gd) -> time step (eq. 12)
//   -> viscous predictor (eq. 5) -> PPE (eq. 9) -> corrector (eq. 10) -> positions (eq. 11)
//   -> particle shifting.
#include <memory>
#include <vector>

#include "sim/enclosed_voids.hpp"
#include "sim/fibre_constraint.hpp"
#include "sim/wall_layer_grid.hpp"
#include "sim/kinematics.hpp"
#include "sim/neighbours.hpp"
#include "sim/pressure.hpp"
#include "sim/rigid_inclusions.hpp"
#include "sim/settings.hpp"
#include "sim/step_context.hpp"
#include "sim/step_phases.hpp"
#include "sim/time_step.hpp"
#include "sim/viscosity.hpp"
#include "sim/walls.hpp"

namespace fibresph {

struct StepReport {
  double dt = 0.0;
  TimeStepLimits limits;
  PressureReport pressure;
  ViscousReport viscous;
  int free_surface_count = 0;
  int fibre_solves = 0;          // extra solves of eqs. 5-11 for the penalty constraint
  double fibre_length_error = 0; // largest |L - L0| / L0 after the constraint
  int fibre_wall_contacts = 0;   // fibres moved out of a wall along their length
  double inclusion_speed = 0;    // largest speed of a rigid inclusion's centre of mass after the step
  StepPhases phases;             // where the step's wall time went
};

template <int D>
class Stepper {
 public:
  Stepper(const SimulationSettings<D>& settings, ParticleSet<D>& particles);

  // Advances by one step of at most max_dt (the time left to the next frame), its limit scaled by
  // limit_scale (the start-up's short steps, time_step.hpp start_up_scale).
  StepReport step(double max_dt, double limit_scale = 1.0);

  // Recomputes neighbours, free-surface flags, shear rate, viscosity and the pressure shown on
  // boundary particles for the current positions, so that a written frame is self-consistent.
  void refresh_diagnostics();

  // After particles were added or taken out (a gate opened).
  void particles_changed() {
    volume_ = particles_.mass.cwiseQuotient(particles_.density);
    fibres_changed();
    inclusion_members_ = inclusion_members(particles_);
  }

  // Whether the initial pressure has been computed (part of a checkpoint: a resumed run must not
  // compute it again).
  bool pressure_initialised() const { return pressure_initialised_; }
  void set_pressure_initialised(bool done) { pressure_initialised_ = done; }
  // pressure.gradient = adaptive: whether the corrector takes the symmetric form now (part of a
  // checkpoint: the choice has hysteresis).
  bool symmetric_gradient() const { return symmetric_gradient_; }
  void set_symmetric_gradient(bool symmetric) {
    symmetric_gradient_ = symmetric;
    if (!settings_.adaptive_pressure_gradient()) return;
    pressure_.use_symmetric_gradient(symmetric);
    walls_.set_surface_without_column(symmetric);
  }

  // The solvers' kept preconditioners, PPE and viscous system (part of a checkpoint: a resumed
  // run's solves go on as the uninterrupted run's), and their reset at a frame
  // (Simulation::run).
  KeptPreconditioner kept_pressure_preconditioner() const { return pressure_.kept_preconditioner(); }
  KeptPreconditioner kept_viscous_preconditioner() const { return viscous_.kept_preconditioner(); }
  void restore_preconditioners(const KeptPreconditioner& pressure, const KeptPreconditioner& viscous) {
    pressure_.restore_preconditioner(pressure);
    viscous_.restore_preconditioner(viscous);
  }
  void forget_preconditioners() {
    pressure_.forget_preconditioner();
    viscous_.forget_preconditioner();
  }

  const NeighbourList<D>& neighbours() const { return neighbours_; }
  const Kernel<D>& kernel() const { return kernel_; }
  const Eigen::VectorXd& volume() const { return volume_; }
  // What this step's operators read (sim/step_context.hpp), with its dt.
  StepContext<D> context(double dt) { return {particles_, neighbours_, correction_, walls_, volume_, dt}; }

 private:
  void prepare();          // neighbours, correction, free surface (timed into phases_)
  // Before the first step: the pressure of the initial state (a full projection of u_0 + dt times
  // the body forces, sim/body_force.hpp, that moves nothing), so that a scheme that carries the
  // pressure starts from a balanced predictor, heavy fibre ends and inclusions included.
  void initialise_pressure();
  void update_rheology();  // shear rate and effective viscosity from the current velocity
  // pressure.gradient = adaptive, a criterion measured on the castings and the dam break
  // (docs/validation.md): the corrected gradient, exact at rest, where the mix is calm (rms speed
  // below pressure.calm_speed), the symmetric one, whose pair forces hold violent flow together,
  // from three times that speed (docs/code-notes.md, "The adaptive gradient").
  void choose_pressure_gradient(double rms);
  // pressure.laplacian_correction_speed: the correction's sweeps only at a calm free surface.
  void choose_pressure_tolerance(double rms);  // pressure.flow_tolerance in flow
  void choose_laplacian_correction(double rms);
  double rms_speed() const;  // sqrt(sum m u^2 / sum m) of the fluid particles
  // Eqs. 5, 6, 9, 10 and 11: predictor, PPE, corrector, position update.
  // again: a repeat for the fibre constraint (sim/viscosity predict_again: the viscosity of the first solve).
  void project_and_move(double dt, StepReport& report, bool again = false);
  double pressure_bound() const;                       // for the symmetric gradient's wave limit
  void solve_step(double dt, StepReport& report);      // project_and_move, again while the fibre constraint asks
  void hold_fibres(StepReport& report);                // fibre lengths and wall contact after the move
  void fibres_changed();                               // the wall layer and the constraint, for a scene with fibres

  const SimulationSettings<D>& settings_;
  ParticleSet<D>& particles_;
  Kernel<D> kernel_;
  WallModel<D> walls_;
  Eigen::VectorXd volume_;
  NeighbourList<D> neighbours_;
  KernelCorrection<D> correction_;
  std::vector<Mat<D>> gradient_;
  ViscousPredictor<D> viscous_;
  PressureProjection<D> pressure_;
  VecArray<D> u_star_;
  int free_surface_count_ = 0;
  EnclosedVoids<D> enclosed_voids_;
  bool pressure_initialised_ = false;
  bool symmetric_gradient_ = true;
  std::unique_ptr<FibreConstraint<D>> fibre_constraint_;  // only with fibres
  WallLayerGrid<D> wall_layer_;             // for fibre-wall contact
  std::vector<char> cleared_;               // mix particles moved out to the clearance this step
  std::vector<std::vector<int>> inclusion_members_;  // each rigid inclusion's particles
  StepPhases phases_;  // this step's, so far
  PhaseClock clock_;
};

}  // namespace fibresph
