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

// A side x side block of mix r0 apart, its first particle at (0.3, 0.3 + r0 / 2), optionally on a
// floor at y = 0.3: a wall layer of three rows r0 apart, each deeper than the last, reaching four
// spacings beyond the block on either side. Not finalised.
inline ParticleSet<2> block_of_mix(int side, double r0, bool with_floor, double mass) {
  std::vector<Vec<2>> mix, wall, normals;
  for (int i = 0; i < side; ++i)
    for (int j = 0; j < side; ++j) mix.push_back(Vec<2>(0.3 + i * r0, 0.3 + (j + 0.5) * r0));
  if (with_floor)
    for (int i = -4; i < side + 4; ++i)
      for (int k = 0; k < 3; ++k) {
        wall.push_back(Vec<2>(0.3 + i * r0, 0.3 - (k + 0.5) * r0));
        normals.push_back(Vec<2>(0.0, 1.0));
      }
  ParticleSet<2> q = hand_made_particles<2>(mix, ParticleKind::fluid, wall, normals, 0.5 * r0, mass);
  for (int k = 0; k < q.size() - q.fluid_count; ++k) q.wall_depth[k] = (k % 3 + 0.5) * r0;
  return q;
}

}  // namespace fibresph::testing
