#include "sim/fibre_wall_contact.hpp"

#include <algorithm>
#include <cmath>

#include "sim/fibres.hpp"

namespace fibresph {

namespace {

// How close (in r0) a fibre's interior may come to a wall surface: a quarter of the spacing, half
// of what a mix particle keeps, so that a fibre lying along a wall at its ends' rest distance is
// left alone, and a fibre is stopped long before it is r0 / 2 deep (a crossing).
constexpr double fibre_wall_clearance = 0.25;

template <int D>
struct Contact {
  double overlap = 0.0;  // clearance - height above the wall surface
  double t = 0.0;        // where along the fibre
  Vec<D> normal = Vec<D>::Zero();
};

template <int D>
Contact<D> deepest(const ParticleSet<D>& particles, const Domain<D>& domain, const WallLayerGrid<D>& walls, double r0,
                   const Vec<D>& xi, const Vec<D>& bond) {
  Contact<D> worst;
  const double length = bond.norm();
  const int samples = static_cast<int>(std::ceil(4.0 * length / r0));
  for (int s = 1; s < samples; ++s) {
    const double t = static_cast<double>(s) / samples;
    if (t * length < r0 || (1.0 - t) * length < r0) continue;  // the ends are the mix's business
    double height;
    Vec<D> normal;
    if (!walls.lowest(particles, domain, xi + t * bond, height, normal)) continue;
    if (fibre_wall_clearance * r0 - height > worst.overlap) worst = {fibre_wall_clearance * r0 - height, t, normal};
  }
  return worst;
}

}  // namespace

template <int D>
int resolve_fibre_wall_contacts(ParticleSet<D>& particles, const Domain<D>& domain, const WallLayerGrid<D>& walls, double r0) {
  if (walls.empty()) return 0;
  const int count = static_cast<int>(particles.fibres.size());
  const double max_step = 0.1 * r0;
  int moved = 0;
#pragma omp parallel for schedule(dynamic, 64) reduction(+ : moved)
  for (int f = 0; f < count; ++f) {
    const FibrePair& fibre = particles.fibres[f];
    const int i = fibre.first, j = fibre.second;
    bool touched = false;
    double moved_by = 0.0;
    for (int sweep = 0; sweep < 4 && moved_by < max_step; ++sweep) {
      const auto c = deepest<D>(particles, domain, walls, r0, particles.position.col(i), fibre_bond(particles, domain, fibre));
      if (c.overlap <= 1e-9 * r0) break;
      touched = true;
      // Least-norm end displacements that move the point at t out along n (by the overlap, or
      // what is left of this step's limit).
      const double shift = std::min(c.overlap, max_step - moved_by);
      moved_by += shift;
      const double wi = 1.0 - c.t, wj = c.t, scale = 1.0 / (wi * wi + wj * wj);
      particles.position.col(i) += scale * wi * shift * c.normal;
      particles.position.col(j) += scale * wj * shift * c.normal;
      const double into = (wi * particles.velocity.col(i) + wj * particles.velocity.col(j)).dot(c.normal);
      if (into < 0.0) {
        particles.velocity.col(i) -= scale * wi * into * c.normal;
        particles.velocity.col(j) -= scale * wj * into * c.normal;
      }
      // Back to its length about its centre of mass, no stretching rate.
      const Vec<D> bond = fibre_bond(particles, domain, fibre);
      const double length = bond.norm();
      const Vec<D> e = bond / length;
      const double share_i = particles.mass[j] / (particles.mass[i] + particles.mass[j]);
      particles.position.col(i) += share_i * (length - fibre.length) * e;
      particles.position.col(j) -= (1.0 - share_i) * (length - fibre.length) * e;
      const double stretching = (particles.velocity.col(j) - particles.velocity.col(i)).dot(e);
      particles.velocity.col(i) += share_i * stretching * e;
      particles.velocity.col(j) -= (1.0 - share_i) * stretching * e;
      domain.wrap(particles.position.col(i));
      domain.wrap(particles.position.col(j));
    }
    moved += touched;
  }
  return moved;
}

template <int D>
double worst_fibre_wall_overlap(const ParticleSet<D>& particles, const Domain<D>& domain, const WallLayerGrid<D>& walls, double r0) {
  double worst = 0.0;
  for (const auto& fibre : particles.fibres)
    worst = std::max(worst, deepest<D>(particles, domain, walls, r0, particles.position.col(fibre.first),
                                    fibre_bond(particles, domain, fibre)).overlap);
  return worst;
}

template int resolve_fibre_wall_contacts<2>(ParticleSet<2>&, const Domain<2>&, const WallLayerGrid<2>&, double);
template int resolve_fibre_wall_contacts<3>(ParticleSet<3>&, const Domain<3>&, const WallLayerGrid<3>&, double);
template double worst_fibre_wall_overlap<2>(const ParticleSet<2>&, const Domain<2>&, const WallLayerGrid<2>&, double);
template double worst_fibre_wall_overlap<3>(const ParticleSet<3>&, const Domain<3>&, const WallLayerGrid<3>&, double);

}  // namespace fibresph
