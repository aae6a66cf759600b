#include "sim/stepper.hpp"

#include <algorithm>

#include "sim/body_force.hpp"
#include "sim/fibre_wall_contact.hpp"
#include "sim/free_surface.hpp"
#include "sim/rigid_inclusions.hpp"
#include "sim/shifting.hpp"
#include "sim/flow_speeds.hpp"
#include "sim/wall_clearance.hpp"

namespace fibresph {

template <int D>
Stepper<D>::Stepper(const SimulationSettings<D>& settings, ParticleSet<D>& particles)
    : settings_(settings),
      particles_(particles),
      kernel_(settings.kernel, settings.h()),
      walls_(particles, settings.walls, settings.r0, settings.symmetric_pressure_gradient()),
      viscous_(settings),
      pressure_(settings),
      wall_layer_(settings.r0) {
  volume_ = particles.mass.cwiseQuotient(particles.density);
  fibres_changed();
  inclusion_members_ = inclusion_members(particles_);
  particles_.effective_viscosity.setConstant(settings.rheology.effective_viscosity(0.0));
}

template <int D>
void Stepper<D>::fibres_changed() {
  if (particles_.fibres.empty()) {
    fibre_constraint_.reset();  // every fibre has spilled, or there were none
    viscous_.keep_strain_for_repeats(false);
    return;
  }
  wall_layer_.build(particles_);
  if (!fibre_constraint_) {
    fibre_constraint_ = make_fibre_constraint(settings_);
    viscous_.keep_strain_for_repeats(fibre_constraint_->solves_step_again());
  }
}

template <int D>
void Stepper<D>::prepare() {
  clock_.lap(phases_.other);
  neighbours_.build(particles_, settings_.domain, kernel_);
  clock_.lap(phases_.neighbours);
  correction_.compute(neighbours_, volume_, settings_.gradient_correction);
  free_surface_count_ = mark_free_surface(correction_.position_divergence, particles_.fluid_count, settings_.surface_threshold(),
                                          settings_.free_surface_hysteresis, particles_.free_surface);
  particles_.surface_pressure.setZero(particles_.fluid_count);
  if (settings_.hold_enclosed_voids) {
    enclosed_voids_.classify(particles_, neighbours_, settings_.domain, settings_.r0);
    free_surface_count_ = static_cast<int>(
        std::count(particles_.free_surface.begin(), particles_.free_surface.begin() + particles_.fluid_count, open_surface));
  }
  clock_.lap(phases_.surface);
}

template <int D>
void Stepper<D>::update_rheology() {
  velocity_gradient(context(0.0), particles_.velocity, gradient_);
#pragma omp parallel for schedule(static)
  for (int a = 0; a < particles_.fluid_count; ++a) particles_.shear_rate[a] = shear_rate(gradient_[a]);
  settings_.rheology.effective_viscosities(particles_.shear_rate, particles_.effective_viscosity);
}

template <int D>
void Stepper<D>::initialise_pressure() {
  pressure_initialised_ = true;
  if (!settings_.pressure_in_predictor()) return;
  prepare();
  const int n = particles_.fluid_count;
  const FlowSpeeds speeds = flow_speeds(particles_, neighbours_, settings_);
  const double dt = time_step(settings_, speeds.cfl, settings_.rheology.max_viscosity(), 0.0, speeds.fastest).dt;
  const VecArray<D> velocity = particles_.velocity;
  u_star_ = particles_.velocity;
  for (int a = 0; a < n; ++a) u_star_.col(a) += dt * body_acceleration(settings_, particles_, a);
  const StepContext<D> step = context(dt);
  pressure_.solve(step, u_star_, false);
  pressure_.correct(step, u_star_);
  particles_.velocity = velocity;
}

template <int D>
double Stepper<D>::rms_speed() const {
  const int n = particles_.fluid_count;
  double sum = 0.0, mass = 0.0;  // in particle order: the same sum at any thread count
  for (int a = 0; a < n; ++a) {
    sum += particles_.mass[a] * particles_.velocity.col(a).squaredNorm();
    mass += particles_.mass[a];
  }
  return mass > 0.0 ? std::sqrt(sum / mass) : 0.0;
}

template <int D>
void Stepper<D>::choose_pressure_gradient(double rms) {
  if (!settings_.adaptive_pressure_gradient()) return;
  if (symmetric_gradient_ && rms < settings_.calm_speed) symmetric_gradient_ = false;
  if (!symmetric_gradient_ && rms > 3.0 * settings_.calm_speed) symmetric_gradient_ = true;
  set_symmetric_gradient(symmetric_gradient_);
}

// The deferred Laplacian correction makes the PPE exact for a linear pressure at a free surface:
// a free surface at rest, where the hydrostatic pressure must come out exact. In flow its sweeps
// cost up to 20 solves a step for little accuracy (docs/benchmarks.md, "Issue 25, first
// steps"), so by default they run only where the mix is calm and has a free surface.
template <int D>
void Stepper<D>::choose_laplacian_correction(double rms) {
  const double below = settings_.laplacian_correction_speed;
  pressure_.use_laplacian_correction(settings_.laplacian_correction &&
                                     (below == 0.0 || (free_surface_count_ > 0 && rms < below)));
}

// The PPE's residual is what holds a mix at rest still: there its error is the spurious current
// (a hydrostatic tank in 3D, pressure.tolerance 1e-8 against 1e-6: 7e-5 against 6e-4 sqrt(g H)).
// In flow it is far below the discretisation's own error: the peers' dam break took 3.96 against
// 4.84 ms a step at 1e-5 for the same front (docs/benchmarks.md, "Issue 25: the neighbour
// search, the PPE's tolerance in flow, the Picard sweeps").
template <int D>
void Stepper<D>::choose_pressure_tolerance(double rms) {
  pressure_.use_tolerance(rms < settings_.calm_speed ? settings_.pressure_solver.tolerance
                                                     : std::max(settings_.pressure_flow_tolerance,
                                                                settings_.pressure_solver.tolerance));
}

template <int D>
StepReport Stepper<D>::step(double max_dt, double limit_scale) {
  StepReport report;
  phases_ = StepPhases{};
  clock_ = PhaseClock{};
  if (!pressure_initialised_) initialise_pressure();
  prepare();
  report.free_surface_count = free_surface_count_;
  // A Newtonian scene needs no velocity gradient, unless shifting carries velocities along.
  if (!settings_.rheology.is_newtonian() || (settings_.shifting && settings_.shifting_velocity_correction))
    update_rheology();
  clock_.lap(phases_.rheology);

  const int n = particles_.fluid_count;
  const FlowSpeeds speeds = flow_speeds(particles_, neighbours_, settings_);
  const double max_mu = n > 0 ? particles_.effective_viscosity.maxCoeff() : 0.0;
  const double rms = rms_speed();
  choose_pressure_gradient(rms);
  choose_laplacian_correction(rms);
  choose_pressure_tolerance(rms);
  report.limits = time_step(settings_, speeds.cfl, max_mu, pressure_.symmetric_gradient() ? pressure_bound() : 0.0, speeds.fastest);
  const double dt = landing_step(limit_scale * report.limits.dt, max_dt);
  report.dt = dt;
  viscous_.use_explicit(report.limits.explicit_viscosity);

  clock_.lap(phases_.other);
  solve_step(dt, report);
  if (settings_.shifting) shift_particles(particles_, neighbours_, settings_, kernel_, volume_, gradient_, dt);
  clock_.lap(phases_.shifting);
  keep_clear_of_walls(particles_, settings_.domain, neighbours_, settings_.r0, settings_.wall_clearance * settings_.r0, &cleared_);
  if (fibre_constraint_) hold_fibres(report);
  if (!inclusion_members_.empty()) {
    restore_inclusion_shapes(particles_, settings_.domain, inclusion_members_);
    report.inclusion_speed = max_inclusion_speed(particles_, inclusion_members_);
  }
  clock_.lap(phases_.other);
  report.phases = phases_;
  return report;
}

// The last step's pressure bounds this one's (the symmetric gradient's wave limit); before the
// first solve, the hydrostatic head of the fluid's extent along gravity stands in for it.
template <int D>
double Stepper<D>::pressure_bound() const {
  const int n = particles_.fluid_count;
  double max_pressure = n > 0 ? particles_.pressure.head(n).maxCoeff() : 0.0;
  if (max_pressure == 0.0 && n > 0 && settings_.gravity.norm() > 0.0) {
    const Vec<D> down = settings_.gravity.normalized();
    double lowest = 1e300, highest = -1e300;
    for (int a = 0; a < n; ++a) {
      const double depth = down.dot(particles_.position.col(a));
      lowest = std::min(lowest, depth);
      highest = std::max(highest, depth);
    }
    max_pressure = settings_.density * settings_.gravity.norm() * (highest - lowest);
  }
  return max_pressure;
}

// Eqs. 5-11, solved again from the step's start while the fibre constraint asks for it (the
// paper's penalty loop).
template <int D>
void Stepper<D>::solve_step(double dt, StepReport& report) {
  if (fibre_constraint_) fibre_constraint_->before_step(particles_);
  for (int attempt = 0;; ++attempt) {
    project_and_move(dt, report, attempt > 0);
    if (!fibre_constraint_ || !fibre_constraint_->solve_again(particles_, dt)) break;
    ++report.fibre_solves;
  }
}

// After the move: the constraint holds the fibres' lengths, then the fibres' wall contact.
template <int D>
void Stepper<D>::hold_fibres(StepReport& report) {
  fibre_constraint_->after_move(context(0.0), cleared_);
  // Last, so that no fibre ends the step through a wall (it moves fibres by at most a fraction of
  // r0, and puts them back to their length).
  if (settings_.fibre_wall_contact)
    report.fibre_wall_contacts = resolve_fibre_wall_contacts(particles_, settings_.domain, wall_layer_, settings_.r0);
  report.fibre_length_error = max_fibre_length_error(particles_, settings_.domain);
}

template <int D>
void Stepper<D>::project_and_move(double dt, StepReport& report, bool again) {
  const int n = particles_.fluid_count;
  const StepContext<D> step = context(dt);
  clock_.lap(phases_.other);
  report.viscous = again ? viscous_.predict_again(step, u_star_, gradient_) : viscous_.predict(step, u_star_, gradient_);
  if (settings_.pressure_steps.carries_pressure && !settings_.pressure_steps.solves_increment) {
    // The PPE projects the velocity without the carried -dt / rho grad p_n, for the whole p_n+1.
#pragma omp parallel for schedule(static)
    for (int a = 0; a < n; ++a)
      u_star_.col(a) += dt / particles_.density[a] * particles_.pressure_gradient.col(a);
  }
  clock_.lap(phases_.viscous);
  report.pressure = pressure_.solve(step, u_star_, settings_.incremental_pressure());
  double ppe = 0.0;
  clock_.lap(ppe);
  phases_.ppe_assembly += report.pressure.assembly_seconds;
  phases_.ppe_solve += ppe - report.pressure.assembly_seconds;
  pressure_.correct(step, u_star_);
  if (!inclusion_members_.empty()) make_inclusion_velocities_rigid(particles_, settings_.domain, inclusion_members_);
#pragma omp parallel for schedule(static)
  for (int a = 0; a < n; ++a) {
    particles_.position.col(a) += dt * particles_.velocity.col(a);
    settings_.domain.wrap(particles_.position.col(a));
  }
  clock_.lap(phases_.corrector);
}

template <int D>
void Stepper<D>::refresh_diagnostics() {
  prepare();
  update_rheology();
  // Boundary particles show the Shepard mean of their fluid neighbours' pressures extrapolated
  // hydrostatically (a display value for the frames; the ghosts the fluid sees are
  // WallModel::pressure_difference's).
  const int n = particles_.fluid_count;
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(particles_.boundary_count());
  Eigen::VectorXd weight = Eigen::VectorXd::Zero(particles_.boundary_count());
  for (int a = 0; a < n; ++a)
    for (int p = neighbours_.begin(a); p < neighbours_.end(a); ++p) {
      const int b = neighbours_.neighbour(p);
      if (b < n) continue;
      const double ghost =
          particles_.pressure[a] - particles_.density[a] * settings_.gravity.dot(neighbours_.r(p));
      sum[b - n] += neighbours_.w(p) * ghost;
      weight[b - n] += neighbours_.w(p);
    }
  for (int k = 0; k < particles_.boundary_count(); ++k)
    particles_.pressure[n + k] = weight[k] > 0.0 ? sum[k] / weight[k] : 0.0;
}

template class Stepper<2>;
template class Stepper<3>;

}  // namespace fibresph
