#pragma once
// The wall layer (the boundary particles next to a wall surface, depth below r0) in cells of r0,
// for contact checks of points that are not particles (along a fibre) against the walls: each wall-layer particle b stands for the patch
// of surface over it, with outward normal n_b and surface point s_b = x_b + d_b n_b. A point p is
// over that patch when it lies within r0 / 2 of the normal through x_b; its height above the
// surface there is (p - x_b).n_b - d_b. Built once, and again when a gate opens.
#include <array>
#include <cmath>
#include <limits>
#include <unordered_map>
#include <vector>

#include "sim/domain.hpp"
#include "sim/particles.hpp"

namespace fibresph {

template <int D>
class WallLayerGrid {
 public:
  explicit WallLayerGrid(double r0) : r0_(r0) {}

  void build(const ParticleSet<D>& particles) {
    cells_.clear();
    for (int k = 0; k < particles.boundary_count(); ++k)
      if (particles.wall_depth[k] < r0_) cells_[key(cell_of(particles.position.col(particles.fluid_count + k)))].push_back(k);
  }
  bool empty() const { return cells_.empty(); }
  // How far sideways from a wall-layer particle its patch reaches.
  static double patch_radius(double r0) { return (D == 2 ? 0.5 : 0.75) * r0; }

  // The lowest height of p above the patches it is over, and that patch's normal; returns false
  // when p is over none of them within reach (2 r0 either side of the surface).
  bool lowest(const ParticleSet<D>& particles, const Domain<D>& domain, Vec<D> p, double& height, Vec<D>& normal) const {
    domain.wrap(p);
    const auto base = cell_of(p);
    double best = std::numeric_limits<double>::infinity();
    Vec<D> best_normal = Vec<D>::Zero();
    for (int c = 0; c < (D == 2 ? 9 : 27); ++c) {
      std::array<long long, D> cell = base;
      for (int d = 0, rest = c; d < D; ++d, rest /= 3) cell[d] += rest % 3 - 1;
      const auto it = cells_.find(key(cell));
      if (it == cells_.end()) continue;
      for (int b : it->second) {
        const Vec<D> n = particles.wall_normal.col(b);
        const Vec<D> r = domain.displacement(p, particles.position.col(particles.fluid_count + b));
        if ((r - r.dot(n) * n).norm() > patch_radius(r0_)) continue;
        const double h = r.dot(n) - particles.wall_depth[b];
        if (std::abs(h) > 2.0 * r0_ || h >= best) continue;
        best = h;
        best_normal = n;
      }
    }
    if (best == std::numeric_limits<double>::infinity()) return false;
    height = best;
    normal = best_normal;
    return true;
  }

 private:
  std::array<long long, D> cell_of(const Vec<D>& x) const {
    std::array<long long, D> c{};
    for (int d = 0; d < D; ++d) c[d] = static_cast<long long>(std::floor(x[d] / r0_));
    return c;
  }
  static long long key(const std::array<long long, D>& c) {
    long long k = 0;
    for (int d = 0; d < D; ++d) k = k * 2000003LL + c[d];
    return k;
  }
  double r0_;
  std::unordered_map<long long, std::vector<int>> cells_;
};

}  // namespace fibresph
