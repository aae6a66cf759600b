#include "sim/wall_clearance.hpp"

namespace fibresph {

template <int D>
int keep_clear_of_walls(ParticleSet<D>& particles, const Domain<D>& domain, const WallLayerGrid<D>& walls, double clearance,
                        std::vector<char>* moved) {
  if (moved) moved->assign(particles.fluid_count, 0);
  if (walls.empty() || clearance <= 0.0) return 0;
  int count = 0;
#pragma omp parallel for schedule(static) reduction(+ : count)
  for (int a = 0; a < particles.fluid_count; ++a) {
    double height;
    Vec<D> normal;
    if (!walls.lowest(particles, domain, particles.position.col(a), height, normal) || height >= clearance) continue;
    particles.position.col(a) += (clearance - height) * normal;
    domain.wrap(particles.position.col(a));
    if (moved) (*moved)[a] = 1;
    ++count;
  }
  return count;
}

template int keep_clear_of_walls<2>(ParticleSet<2>&, const Domain<2>&, const WallLayerGrid<2>&, double, std::vector<char>*);
template int keep_clear_of_walls<3>(ParticleSet<3>&, const Domain<3>&, const WallLayerGrid<3>&, double, std::vector<char>*);

}  // namespace fibresph
