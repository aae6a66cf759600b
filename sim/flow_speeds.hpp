#pragma once
// The speeds the time step is bounded by (sim/time_step.hpp).
//
// Eq. 12's CFL bound, dt <= alpha1 r0 / V, keeps the particles' moves within a step small against
// their spacing, so that the positions the PPE was solved on still describe the flow after the
// move. What distorts the neighbourhoods is the particles' motion relative to each other, not the
// motion of the whole neighbourhood: a sheet running up a wall at 11 m/s as one body (the peers'
// dam break after the impact) moves with its neighbours. So by default (time.cfl_speed = relative)
// V is the largest of a particle's speeds relative to its neighbours within the support, relative
// to a wall neighbour only the part along the wall's normal, the part that closes on it (sliding
// along a wall leaves the wall's ghost values, built from its normal, as they are), and its own
// speed up to the viscous speed mu_a / (rho_a r0), the speed at which the cell Reynolds number
// rho |u| r0 / mu is 1. That last part keeps the paper's bound where viscosity rules the flow: the
// implicit viscous step couples a particle to all the mix its momentum diffuses through in a step,
// and it is there that longer steps were measured to cost accuracy (docs/benchmarks.md, "Issue 25:
// a CFL bound on the relative speed"):
//  - the 2D slump's deposit ends 2.37 r0 off lubrication's profile with relative speeds alone,
//    1.85 r0 with the paper's bound (its test allows 2 r0);
//  - a channel sliding along a friction wall feels its wall stress 6.7 % off, 1.6 % with it.
// For water (mu / (rho r0) = 4e-8 m/s at r0 = 24 mm) only the relative speeds are left; for a
// Bingham mix (150 Pa s and more yielded, 20 m/s and more at r0 = 3 mm), the paper's bound.
// time.cfl_speed = absolute is the paper's V_max, each particle's own speed.
//
// Neither counts spray (sim/spray.hpp): it flies ballistically, held at p = 0. What a relative
// speed cannot see is a particle closing on a body beyond its support, a drop falling onto the
// pool or a jet onto a wall. The reach bound does, on every particle: dt <= c_r r0 / |u|_max
// (time.reach_coefficient), so that a particle moves less than the support per step and is within
// reach of what it closes on at least one step before it could arrive.
#include <algorithm>
#include <cmath>
#include <vector>

#include "sim/neighbours.hpp"
#include "sim/particles.hpp"
#include "sim/settings.hpp"
#include "sim/spray.hpp"

namespace fibresph {

struct FlowSpeeds {
  double cfl = 0.0;      // V of eq. 12 (time.cfl_speed)
  double fastest = 0.0;  // the largest speed of any moving particle, for the reach bound
};

// Of one particle a: its largest speed relative to its fluid neighbours and along a wall
// neighbour's normal, and its own speed up to the viscous speed.
template <int D>
double relative_speed(const ParticleSet<D>& particles, const NeighbourList<D>& neighbours,
                      const std::vector<WallSettings<D>>& walls, double r0, int a) {
  const int n = particles.fluid_count;
  const Vec<D> u_a = particles.velocity.col(a);
  const double viscous = std::min(u_a.norm(), particles.effective_viscosity[a] / (particles.density[a] * r0));
  double largest = viscous * viscous;  // squared
  for (int p = neighbours.begin(a); p < neighbours.end(a); ++p) {
    const int b = neighbours.neighbour(p);
    if (b < n) {
      largest = std::max(largest, (u_a - particles.velocity.col(b)).squaredNorm());
    } else {
      const int k = b - n;
      const double closing = (u_a - walls[particles.wall_index[k]].velocity).dot(particles.wall_normal.col(k));
      largest = std::max(largest, closing * closing);
    }
  }
  return std::sqrt(largest);
}

template <int D>
FlowSpeeds flow_speeds(const ParticleSet<D>& particles, const NeighbourList<D>& neighbours,
                       const SimulationSettings<D>& settings) {
  const bool relative = settings.cfl_speed == CflSpeed::relative;
  double cfl = 0.0, fastest = 0.0;
  const int n = particles.fluid_count;
#pragma omp parallel for schedule(static) reduction(max : cfl, fastest)
  for (int a = 0; a < n; ++a) {
    const double speed = particles.velocity.col(a).norm();
    fastest = std::max(fastest, speed);
    if (is_spray(particles, neighbours, a)) continue;
    cfl = std::max(cfl, relative ? relative_speed(particles, neighbours, settings.walls, settings.r0, a) : speed);
  }
  return {cfl, fastest};
}

}  // namespace fibresph
