#pragma once
// What the operators of one step (the velocity gradient, the viscous predictor of eq. 5, the PPE
// of eq. 9 and the corrector of eq. 10) all read: the particles, their neighbour pairs, the
// kernel correction L_a, the walls' ghosts, each particle's volume V_a and dt. The stepper builds
// it once per step (sim/stepper.cpp); the operators take it instead of six arguments each.
#include <Eigen/Core>

#include "sim/kinematics.hpp"
#include "sim/neighbours.hpp"
#include "sim/particles.hpp"
#include "sim/walls.hpp"

namespace fibresph {

template <int D>
struct StepContext {
  // The PPE writes the pressure and the predictor the Picard sweeps' viscosity into it; the
  // operators that only read take it the same way.
  ParticleSet<D>& particles;
  const NeighbourList<D>& neighbours;
  const KernelCorrection<D>& correction;
  const WallModel<D>& walls;
  const Eigen::VectorXd& volume;  // V_a = m_a / rho_a of the seeded lattice
  double dt;                      // 0 before the step's dt is chosen (the rheology's velocity gradient needs none)

  int fluid_count() const { return particles.fluid_count; }
};

}  // namespace fibresph
