#pragma once
// The time loop: steps, guards, and the output cadence. Output goes through an observer, so sim/
// knows nothing of file formats.
#include <chrono>

#include "sim/guards.hpp"
#include "sim/rest_criterion.hpp"
#include "sim/stepper.hpp"

namespace fibresph {

struct StepRecord {
  double time = 0.0;
  long step = 0;
  double dt = 0.0;
  double kinetic_energy = 0.0;  // of the fluid [J, or J/m in 2D]
  double max_speed = 0.0;
  double rms_speed = 0.0;  // sqrt(2 E_k / M) of the fluid
  double volume_drift = 0.0;  // the mix's volume by its particles' packing, relative to its start (sim/volume_correction)
  int ppe_iterations = 0;
  double ppe_residual = 0.0;
  int viscous_iterations = 0;
  int yield_iterations = 0;    // an exact-yield formulation's iterations (sim/yield_formulation.hpp)
  double yield_residual = 0.0; // and its last residual [1/s]
  int free_surface_count = 0;
  double fibre_length_error = 0.0;  // largest |L - L0| / L0 after the step
  int fibre_solves = 0;             // extra solves of the step for the penalty constraint
  int fibre_wall_contacts = 0;      // fibres moved out of a wall along their length
  double inclusion_speed = 0.0;     // largest speed of a rigid inclusion's centre of mass
  double spilled_fraction = 0.0;    // mix mass that has left the domain (domain.outflow = spill) / the mix's mass at the start
  double wall_seconds = 0.0;
  StepPhases phases;  // where this step's wall time went (sim/step_phases.hpp)
};

// Everything of the time loop besides the particles that the next step depends on: with the
// particle set it is a checkpoint, from which a run continues exactly as it would have.
struct SimulationState {
  double time = 0.0;
  long step = 0;
  long frame = 0;           // frames written so far
  double next_frame = 0.0;  // time of the next frame
  std::vector<bool> opened; // per wall: a gate already taken out
  double resting_since = -1.0;
  bool pressure_initialised = false;
  bool symmetric_gradient = true;  // Stepper::symmetric_gradient (pressure.gradient = adaptive)
  double spilled_mass = 0.0;        // mix mass taken out after leaving the domain, so far
  double start_mass = 0.0;          // the mix's mass at the start (the spilled fraction's reference)
  double wall_seconds = 0.0;  // of the run so far, so that a resumed run's clock goes on
  KeptPreconditioner pressure_preconditioner, viscous_preconditioner;  // Stepper's, for a bit-for-bit resume
};

template <int D>
class SimulationObserver {
 public:
  virtual ~SimulationObserver() = default;
  virtual void on_step(const ParticleSet<D>&, const StepRecord&) {}
  // last_good: the frame is the state before a step that went unstable.
  virtual void on_frame(const ParticleSet<D>&, const StepRecord&, bool last_good) { (void)last_good; }
  // Asked after every step (and told after every frame): a checkpoint of this state is due.
  virtual bool checkpoint_due() { return false; }
  virtual void on_checkpoint(const ParticleSet<D>&, const SimulationState&) {}
  // Asked after every step: end the run now (a signal), after a frame and a checkpoint.
  virtual bool stop_requested() { return false; }
  // A step failed a guard and is taken again with a smaller dt (what failed, and the new limit).
  virtual void on_retry(const std::string& what) { (void)what; }
  // Mix left the domain and was taken out (domain.outflow = spill): how much, and where.
  virtual void on_spill(const std::string& what) { (void)what; }
};

enum class RunEnd { end_time, at_rest, stopped };

template <int D>
class Simulation {
 public:
  Simulation(SimulationSettings<D> settings, ParticleSet<D> particles);

  // Runs to settings.end_time, until the fluid has come to rest (settings.rest_speed), or until
  // the observer asks it to stop. Throws InstabilityError after handing the last good state to
  // on_frame. A resumed simulation (restore) goes on from its state without writing its first
  // frame again.
  RunEnd run(SimulationObserver<D>& observer);

  SimulationState state() const;
  // The time loop's state of a checkpoint; the particles come with the constructor.
  void restore(const SimulationState& state);

  // Advances until time >= until without output (tests drive the loop this way).
  void advance(double until);
  // One step of at most max_dt, with the guards (and their retries with dt halved).
  void step(double max_dt) { guarded_step(max_dt, nullptr); }

  const ParticleSet<D>& particles() const { return particles_; }
  ParticleSet<D>& particles() { return particles_; }
  const SimulationSettings<D>& settings() const { return settings_; }
  Stepper<D>& stepper() { return stepper_; }
  double time() const { return time_; }
  long step_count() const { return step_; }
  const StepRecord& last_record() const { return record_; }
  // The time from which the fluid was at rest when run() ended early; negative otherwise.
  double came_to_rest_at() const { return came_to_rest_at_; }

 private:
  StepRecord take_step(double max_dt);
  // take_step, checked by the guards; a step that fails one is taken again from the state before
  // it with dt halved, up to settings.step_retries times, before the InstabilityError goes on
  // (with the state before the step restored).
  void guarded_step(double max_dt, SimulationObserver<D>* observer);
  // What a step changes, to take it again.
  struct Snapshot {
    ParticleSet<D> stepped;  // the particle arrays a step changes (FieldInfo::stepped), the others empty
    double time = 0.0;
    long step = 0;
    StepRecord record;
    bool pressure_initialised = false;
    bool symmetric_gradient = true;
  };
  void save(Snapshot& s) const;
  void restore(const Snapshot& s);
  // Gates whose time has come leave the particle set; steps end on the next gate time.
  void open_gates();
  double next_gate_time() const;
  void fill_record(const StepReport& report);
  // domain.outflow = spill: takes out the mix that the accepted step moved out of the domain.
  void spill_outflow(SimulationObserver<D>* observer);

  SimulationSettings<D> settings_;
  ParticleSet<D> particles_;
  Stepper<D> stepper_;
  double time_ = 0.0;
  long step_ = 0;
  std::vector<bool> opened_;  // per wall: a gate already taken out
  StepRecord record_;
  RestCriterion rest_;
  double came_to_rest_at_ = -1.0;
  long frame_ = 0;
  double next_frame_ = 0.0;
  Snapshot before_step_;
  double energy_floor_ = 0.0;  // kinetic energy of the mix moving at sqrt(|g| r0)
  double start_mass_ = 0.0;    // of the mix
  double spilled_mass_ = 0.0;  // of the mix, taken out after leaving the domain
  StepReport last_report_;
  bool resumed_ = false;
  double wall_seconds_before_ = 0.0;  // of the run before it was resumed
  std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
};

}  // namespace fibresph
