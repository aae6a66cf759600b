#pragma once
// Wall seconds of a step's parts, in the order of Stepper::step (sim/stepper.hpp), so that the
// bench can say where a step's time goes (docs/benchmarks.md, "Profile of a step") without a
// profiler. A clock read per phase, a few per step: nothing against a step's milliseconds.
#include <omp.h>

namespace fibresph {

struct StepPhases {
  double neighbours = 0.0;    // the cell-grid search
  double surface = 0.0;       // kernel correction, free surface, enclosed voids
  double rheology = 0.0;      // velocity gradient, shear rate, effective viscosity
  double viscous = 0.0;       // the predictor (eq. 5), its solves and Picard sweeps
  double ppe_assembly = 0.0;  // the PPE's rows (eq. 9) and the solver's set-up
  double ppe_solve = 0.0;     // its solves (and the Laplacian correction's sweeps)
  double corrector = 0.0;     // eqs. 10 and 11: the pressure gradient, the new velocities and positions
  double shifting = 0.0;      // particle shifting, with its refresh of the pairs' geometry
  double other = 0.0;         // the time step, wall clearance, fibres, inclusions

  double total() const {
    return neighbours + surface + rheology + viscous + ppe_assembly + ppe_solve + corrector + shifting + other;
  }
  StepPhases& operator+=(const StepPhases& o) {
    neighbours += o.neighbours;
    surface += o.surface;
    rheology += o.rheology;
    viscous += o.viscous;
    ppe_assembly += o.ppe_assembly;
    ppe_solve += o.ppe_solve;
    corrector += o.corrector;
    shifting += o.shifting;
    other += o.other;
    return *this;
  }
};

// Adds the seconds since the last lap (or the start) to a phase.
class PhaseClock {
 public:
  PhaseClock() : last_(omp_get_wtime()) {}
  void lap(double& phase) {
    const double now = omp_get_wtime();
    phase += now - last_;
    last_ = now;
  }

 private:
  double last_;
};

}  // namespace fibresph
