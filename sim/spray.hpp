#pragma once
// Spray: open-surface particles with no neighbour that is a wall or carries an unknown pressure
// (only other surface particles, or none, within the support). The PPE holds them at p = 0 and
// no wall is near, so they fly ballistically, and eq. 12's CFL bound, which keeps a particle's
// move per step small against its neighbours' spacing, has nothing to protect there. In a dam
// break the jet thrown up the far wall breaks into such drops at up to twice the bulk's speed, and
// with the CFL on them the number of steps follows a few drops (docs/benchmarks.md, "Issue 25,
// first steps"). So they count in no CFL speed, only in the reach bound every particle has
// (sim/flow_speeds.hpp): a drop closing on the bulk or a wall is within reach of it for at least
// one step before it could arrive. Fibre ends and inclusion members are never spray: a constraint
// or a rigid body ties them to particles beyond the support.
#include <algorithm>

#include "sim/free_surface.hpp"
#include "sim/neighbours.hpp"
#include "sim/particles.hpp"

namespace fibresph {

template <int D>
bool is_spray(const ParticleSet<D>& particles, const NeighbourList<D>& neighbours, int a) {
  if (particles.free_surface[a] != open_surface) return false;
  if (!particles.fibre_id.empty() && particles.fibre_id[a] >= 0) return false;
  if (!particles.inclusion_id.empty() && particles.inclusion_id[a] >= 0) return false;
  const int n = particles.fluid_count;
  for (int p = neighbours.begin(a); p < neighbours.end(a); ++p) {
    const int b = neighbours.neighbour(p);
    if (b >= n || particles.free_surface[b] == interior_particle) return false;
  }
  return true;
}

}  // namespace fibresph
