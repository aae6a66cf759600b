#include "sim/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

namespace fibresph {

template <int D>
Simulation<D>::Simulation(SimulationSettings<D> settings, ParticleSet<D> particles)
    : settings_(std::move(settings)), particles_(std::move(particles)), stepper_(settings_, particles_),
      rest_(settings_.rest_speed, settings_.rest_duration) {
  // A boundary particle's wall_index is a row of the wall table (io builds the table in the
  // seeding's numbering, by name).
  for (int w : particles_.wall_index)
    if (w < 0 || w >= static_cast<int>(settings_.walls.size()))
      throw std::invalid_argument("a boundary particle belongs to wall " + std::to_string(w) + ", but the settings have " +
                                  std::to_string(settings_.walls.size()) + " walls");
  double mass = 0.0;
  for (int a = 0; a < particles_.fluid_count; ++a) mass += particles_.mass[a];
  energy_floor_ = 0.5 * mass * settings_.gravity.norm() * settings_.r0;
  start_mass_ = mass;
}

template <int D>
void Simulation<D>::save(Snapshot& s) const {
  for_each_field(
      [](const FieldInfo& field, auto& saved, const auto& now) {
        if (field.stepped) saved = now;
      },
      s.stepped, particles_);
  s.time = time_;
  s.step = step_;
  s.record = record_;
  s.pressure_initialised = stepper_.pressure_initialised();
  s.symmetric_gradient = stepper_.symmetric_gradient();
}

template <int D>
void Simulation<D>::restore(const Snapshot& s) {
  for_each_field(
      [](const FieldInfo& field, auto& now, const auto& saved) {
        if (field.stepped) now = saved;
      },
      particles_, s.stepped);
  time_ = s.time;
  step_ = s.step;
  record_ = s.record;
  stepper_.set_pressure_initialised(s.pressure_initialised);
  stepper_.set_symmetric_gradient(s.symmetric_gradient);
}

template <int D>
void Simulation<D>::guarded_step(double max_dt, SimulationObserver<D>* observer) {
  save(before_step_);
  double limit = max_dt;
  for (int attempt = 0;; ++attempt) {
    try {
      take_step(limit);
      // A jump of the kinetic energy by orders of magnitude in one step is a blow-up on its way,
      // before any value is non-finite.
      const double before = std::max(before_step_.record.kinetic_energy, energy_floor_);
      if (record_.kinetic_energy > settings_.energy_jump * before && before > 0.0) {
        std::vector<int> fastest;
        double top = -1.0;
        for (int a = 0; a < particles_.fluid_count; ++a)
          if (particles_.velocity.col(a).norm() > top) {
            top = particles_.velocity.col(a).norm();
            fastest = {a};
          }
        std::ostringstream detail;
        detail << "E_k from " << before_step_.record.kinetic_energy << " to " << record_.kinetic_energy
               << " in one step, more than guards.energy_jump = " << settings_.energy_jump << " times; fastest |u| = " << top
               << " m/s";
        throw InstabilityError(step_, time_, "kinetic energy jump", fastest, detail.str());
      }
      spill_outflow(observer);
      return;
    } catch (const InstabilityError& error) {
      const double tried = time_ > before_step_.time ? time_ - before_step_.time : std::min(limit, before_step_.record.dt);
      restore(before_step_);
      if (attempt >= settings_.step_retries || !(tried > 0.0)) throw;
      limit = 0.5 * tried;
      if (observer) {
        std::ostringstream what;
        what << "step " << step_ + 1 << " (t = " << time_ << " s) failed: " << error.what() << "; taking it again with dt <= "
             << limit << " s (retry " << attempt + 1 << " of " << settings_.step_retries << ")";
        observer->on_retry(what.str());
      }
    }
  }
}

template <int D>
void Simulation<D>::fill_record(const StepReport& report) {
  const int n = particles_.fluid_count;
  record_.time = time_;
  record_.step = step_;
  record_.dt = report.dt;
  double energy = 0.0, max_speed = 0.0, mass = 0.0;
  for (int a = 0; a < n; ++a) {
    const double v2 = particles_.velocity.col(a).squaredNorm();
    energy += 0.5 * particles_.mass[a] * v2;
    mass += particles_.mass[a];
    max_speed = std::max(max_speed, v2);
  }
  record_.kinetic_energy = energy;
  record_.max_speed = std::sqrt(max_speed);
  record_.rms_speed = mass > 0.0 ? std::sqrt(2.0 * energy / mass) : 0.0;
  record_.phases = report.phases;
  record_.ppe_iterations = report.pressure.iterations;
  record_.ppe_residual = report.pressure.residual;
  record_.volume_drift = report.pressure.volume_drift;
  record_.viscous_iterations = report.viscous.iterations;
  record_.yield_iterations = report.viscous.yield_iterations;
  record_.yield_residual = report.viscous.yield_residual;
  record_.free_surface_count = report.free_surface_count;
  record_.fibre_length_error = report.fibre_length_error;
  record_.fibre_solves = report.fibre_solves;
  record_.fibre_wall_contacts = report.fibre_wall_contacts;
  record_.inclusion_speed = report.inclusion_speed;
  record_.spilled_fraction = start_mass_ > 0.0 ? spilled_mass_ / start_mass_ : 0.0;
  record_.wall_seconds =
      wall_seconds_before_ + std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
}

template <int D>
void Simulation<D>::open_gates() {
  opened_.resize(settings_.walls.size(), false);
  for (std::size_t w = 0; w < settings_.walls.size(); ++w)
    if (!opened_[w] && settings_.walls[w].removed_at <= time_ * (1.0 + 1e-12)) {
      particles_.remove_wall_particles(static_cast<int>(w));
      stepper_.particles_changed();
      opened_[w] = true;
    }
}

template <int D>
double Simulation<D>::next_gate_time() const {
  double next = std::numeric_limits<double>::infinity();
  for (std::size_t w = 0; w < settings_.walls.size(); ++w)
    if ((w >= opened_.size() || !opened_[w]) && settings_.walls[w].removed_at > time_)
      next = std::min(next, settings_.walls[w].removed_at);
  return next;
}

template <int D>
StepRecord Simulation<D>::take_step(double max_dt) {
  max_dt = std::min(max_dt, next_gate_time() - time_);
  StepReport report;
  try {
    report = stepper_.step(max_dt, start_up_scale(step_, settings_.pressure_in_predictor()));
  } catch (const std::exception& error) {
    throw InstabilityError(step_ + 1, time_, "step failed", {}, error.what());
  }
  time_ += report.dt;
  ++step_;
  check_step(particles_, settings_, report, step_, time_);
  fill_record(report);
  last_report_ = report;
  return record_;
}

template <int D>
void Simulation<D>::spill_outflow(SimulationObserver<D>* observer) {
  if (!settings_.outflow_spills) return;
  const int n = particles_.fluid_count;
  int first = 0;
  while (first < n && settings_.domain.contains(particles_.position.col(first))) ++first;
  if (first == n) return;  // the usual step: nothing left, nothing allocated
  std::vector<char> leaving(n, 0);
  for (int a = first; a < n; ++a) leaving[a] = !settings_.domain.contains(particles_.position.col(a));
  const Vec<D> where = particles_.position.col(first);
  double mass = particles_.mass.head(particles_.fluid_count).sum();
  const std::size_t fibres = particles_.fibres.size(), inclusions = particles_.inclusions.size();
  const int removed = particles_.remove_fluid_particles(std::move(leaving));
  mass -= particles_.mass.head(particles_.fluid_count).sum();
  spilled_mass_ += mass;
  stepper_.particles_changed();
  fill_record(last_report_);
  if (!observer) return;
  std::ostringstream what;
  what << "t = " << time_ << " s: " << removed << " mix particle" << (removed == 1 ? "" : "s");
  if (fibres > particles_.fibres.size()) what << " (with " << fibres - particles_.fibres.size() << " fibre" << (fibres - particles_.fibres.size() == 1 ? "" : "s") << ")";
  if (inclusions > particles_.inclusions.size())
    what << " (with " << inclusions - particles_.inclusions.size() << " rigid inclusion"
         << (inclusions - particles_.inclusions.size() == 1 ? "" : "s") << ")";
  what << " left the domain, the first at (";
  for (int k = 0; k < D; ++k) what << (k ? ", " : "") << where[k];
  what << ") m, and " << (removed == 1 ? "is" : "are") << " counted as spilled: " << 100.0 * record_.spilled_fraction
       << " % of the mix so far (domain.outflow = spill)";
  observer->on_spill(what.str());
}

template <int D>
void Simulation<D>::advance(double until) {
  while (time_ < until * (1.0 - 1e-12)) {
    open_gates();
    guarded_step(until - time_, nullptr);
  }
}

template <int D>
SimulationState Simulation<D>::state() const {
  SimulationState s;
  s.time = time_;
  s.step = step_;
  s.frame = frame_;
  s.next_frame = next_frame_;
  s.opened = opened_;
  s.resting_since = rest_.resting_since();
  s.pressure_initialised = stepper_.pressure_initialised();
  s.symmetric_gradient = stepper_.symmetric_gradient();
  s.spilled_mass = spilled_mass_;
  s.start_mass = start_mass_;
  s.wall_seconds = record_.wall_seconds;
  s.pressure_preconditioner = stepper_.kept_pressure_preconditioner();
  s.viscous_preconditioner = stepper_.kept_viscous_preconditioner();
  return s;
}

template <int D>
void Simulation<D>::restore(const SimulationState& s) {
  time_ = s.time;
  step_ = s.step;
  frame_ = s.frame;
  next_frame_ = s.next_frame;
  opened_ = s.opened;
  rest_.restore(s.resting_since);
  stepper_.set_pressure_initialised(s.pressure_initialised);
  stepper_.set_symmetric_gradient(s.symmetric_gradient);
  spilled_mass_ = s.spilled_mass;
  if (s.start_mass > 0.0) start_mass_ = s.start_mass;
  wall_seconds_before_ = s.wall_seconds;
  stepper_.restore_preconditioners(s.pressure_preconditioner, s.viscous_preconditioner);
  started_ = std::chrono::steady_clock::now();
  resumed_ = true;
}

template <int D>
RunEnd Simulation<D>::run(SimulationObserver<D>& observer) {
  const double end = settings_.end_time;
  const double interval = settings_.output_interval;
  stepper_.refresh_diagnostics();
  fill_record(StepReport{});
  if (!resumed_) {
    observer.on_frame(particles_, record_, false);
    frame_ = 1;
    next_frame_ = std::min(end, interval);
    observer.on_checkpoint(particles_, state());
  }

  while (time_ < end * (1.0 - 1e-12)) {
    open_gates();
    try {
      guarded_step(next_frame_ - time_, &observer);
    } catch (const std::exception&) {
      // guarded_step has put back the state before the step: the last good one.
      stepper_.refresh_diagnostics();
      observer.on_frame(particles_, record_, true);
      throw;
    }
    observer.on_step(particles_, record_);
    const bool at_rest = rest_.update(time_, record_.rms_speed, std::isfinite(next_gate_time()));
    const bool stop = observer.stop_requested();
    const bool frame_due = at_rest || time_ >= next_frame_ * (1.0 - 1e-12);
    if (stop && !frame_due) {
      // The checkpoint first: the frame's diagnostics (refresh_diagnostics) must not become part
      // of the state a resumed run starts from, which the uninterrupted run never had.
      observer.on_checkpoint(particles_, state());
      stepper_.refresh_diagnostics();
      observer.on_frame(particles_, record_, false);
      return RunEnd::stopped;
    }
    if (frame_due) {
      stepper_.refresh_diagnostics();
      observer.on_frame(particles_, record_, false);
      ++frame_;
      next_frame_ = std::min(end, frame_ * interval);
      // The kept multigrid hierarchies start afresh at every frame, so that the frame's
      // checkpoint, the one a resume usually starts from, need not carry them (the matrices
      // they were built for are several times the particles' size); one set-up a frame.
      stepper_.forget_preconditioners();
    }
    // A checkpoint is the state before the next step: written after the frame it goes with.
    if (frame_due || observer.checkpoint_due()) observer.on_checkpoint(particles_, state());
    if (at_rest) {
      came_to_rest_at_ = rest_.resting_since();
      return RunEnd::at_rest;
    }
    if (stop) return RunEnd::stopped;
  }
  return RunEnd::end_time;
}

template class Simulation<2>;
template class Simulation<3>;

}  // namespace fibresph
