#pragma once
// What an operator's unit test on hand-placed particles needs to build a step (sim/step_context.hpp):
// settings, the particles, their neighbours, kernel correction, walls and volumes.
#include <vector>

#include "sim/kinematics.hpp"
#include "sim/neighbours.hpp"
#include "sim/settings.hpp"
#include "sim/step_context.hpp"
#include "sim/walls.hpp"

namespace fibresph::testing {

struct HandMadeStep {
  SimulationSettings<2> settings;
  ParticleSet<2> q;
  NeighbourList<2> neighbours;
  KernelCorrection<2> correction;
  std::vector<WallSettings<2>> walls{WallSettings<2>{}};
  Eigen::VectorXd volume;

  // Once q is laid out: finalises it, then its neighbours, volumes and kernel correction.
  void prepare() {
    q.finalise();
    neighbours.build(q, settings.domain, Kernel<2>(settings.kernel, settings.h()));
    volume = q.mass.cwiseQuotient(q.density);
    correction.compute(neighbours, volume, true);
  }
  StepContext<2> step(const WallModel<2>& model, double dt) { return {q, neighbours, correction, model, volume, dt}; }
};

}  // namespace fibresph::testing
