#include "sim/wall_clearance.hpp"

#include "sim/wall_layer_grid.hpp"

namespace fibresph {

template <int D>
int keep_clear_of_walls(ParticleSet<D>& particles, const Domain<D>& domain, const NeighbourList<D>& neighbours, double r0,
                        double clearance, std::vector<char>* moved) {
  const int n = particles.fluid_count;
  if (moved) moved->assign(n, 0);
  if (clearance <= 0.0 || particles.boundary_count() == 0) return 0;
  const double reach = WallLayerGrid<D>::patch_radius(r0);
  int count = 0;
#pragma omp parallel for schedule(static) reduction(+ : count)
  for (int a = 0; a < n; ++a) {
    double lowest = clearance;
    Vec<D> normal = Vec<D>::Zero();
    for (int p = neighbours.begin(a); p < neighbours.end(a); ++p) {
      const int b = neighbours.neighbour(p);
      if (b < n || particles.wall_depth[b - n] >= r0) continue;
      const Vec<D> nb = particles.wall_normal.col(b - n);
      const Vec<D> r = domain.displacement(particles.position.col(a), particles.position.col(b));
      if ((r - r.dot(nb) * nb).norm() > reach) continue;
      const double height = r.dot(nb) - particles.wall_depth[b - n];
      if (height < lowest && height > -2.0 * r0) lowest = height, normal = nb;
    }
    if (lowest >= clearance) continue;
    particles.position.col(a) += (clearance - lowest) * normal;
    domain.wrap(particles.position.col(a));
    if (moved) (*moved)[a] = 1;
    ++count;
  }
  return count;
}

template int keep_clear_of_walls<2>(ParticleSet<2>&, const Domain<2>&, const NeighbourList<2>&, double, double, std::vector<char>*);
template int keep_clear_of_walls<3>(ParticleSet<3>&, const Domain<3>&, const NeighbourList<3>&, double, double, std::vector<char>*);

}  // namespace fibresph
