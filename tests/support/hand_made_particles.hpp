#pragma once
// A particle set laid out by hand for unit tests: mix particles at given places (all at rest, of
// one mass) and a wall layer of given places and outward normals, each r0 / 2 behind the surface.
#include <vector>

#include "sim/particles.hpp"

namespace fibresph::testing {

template <int D>
ParticleSet<D> hand_made_particles(const std::vector<Vec<D>>& mix, ParticleKind mix_kind, const std::vector<Vec<D>>& wall,
                                   const std::vector<Vec<D>>& wall_normals, double wall_depth, double mass = 0.1) {
  ParticleSet<D> q;
  const int nf = static_cast<int>(mix.size()), nb = static_cast<int>(wall.size()), n = nf + nb;
  q.position.resize(D, n);
  q.velocity = VecArray<D>::Zero(D, n);
  q.mass = Eigen::VectorXd::Constant(n, mass);
  q.density = Eigen::VectorXd::Constant(n, 2411.0);
  q.pressure = Eigen::VectorXd::Zero(n);
  q.kind.assign(n, ParticleKind::wall);
  q.fluid_count = nf;
  for (int a = 0; a < nf; ++a) {
    q.position.col(a) = mix[a];
    q.kind[a] = mix_kind;
  }
  q.wall_normal.resize(D, nb);
  q.wall_depth = Eigen::VectorXd::Constant(nb, wall_depth);
  q.wall_index.assign(nb, 0);
  for (int k = 0; k < nb; ++k) {
    q.position.col(nf + k) = wall[k];
    q.wall_normal.col(k) = wall_normals[k];
  }
  return q;
}

}  // namespace fibresph::testing
