#include "postproc/mesh_wall_metrics.hpp"

#include <cmath>

namespace fibresph::postproc {

MeshWallMetrics::MeshWallMetrics(const std::vector<geometry::MeshWall>& meshes, double r0, const Vec<3>& domain_min,
                                 const Vec<3>& domain_max)
    : r0_(r0), domain_min_(domain_min), domain_max_(domain_max) {
  for (const auto& m : meshes) solid_.unite(geometry::Solid3D::read(m.file, m.scale, m.translate));
  if (solid_.empty()) return;
  long total = 1;
  for (int k = 0; k < 3; ++k) {
    cells_[k] = std::max(1, static_cast<int>(std::ceil((domain_max[k] - domain_min[k]) / r0)));
    total *= cells_[k];
  }
  cell_state_.assign(total, 2);
  for (int i = 0; i < cells_[0]; ++i)
    for (int j = 0; j < cells_[1]; ++j)
      for (int k = 0; k < cells_[2]; ++k) {
        const Vec<3> centre = domain_min + r0 * Vec<3>(i + 0.5, j + 0.5, k + 0.5);
        // A cell whose centre is farther from the surface than its half-diagonal (0.87 r0) lies
        // wholly on one side; inside, a particle anywhere in it is deeper than r0 / 2 only when
        // the centre is deeper than 0.87 r0 + r0 / 2.
        const double d = solid_.distance(centre);
        if (d <= 0.87 * r0) continue;
        const bool inside = solid_.contains(centre);
        if (inside && d <= 1.37 * r0) continue;
        cell_state_[(static_cast<long>(i) * cells_[1] + j) * cells_[2] + k] = inside ? 1 : 0;
      }
}

double MeshWallMetrics::depth(const Vec<3>& x) const {
  std::array<int, 3> c{};
  for (int k = 0; k < 3; ++k) {
    c[k] = static_cast<int>(std::floor((x[k] - domain_min_[k]) / r0_));
    if (c[k] < 0 || c[k] >= cells_[k]) return solid_.contains(x) ? solid_.distance(x) : 0.0;
  }
  const auto state = cell_state_[(static_cast<long>(c[0]) * cells_[1] + c[1]) * cells_[2] + c[2]];
  if (state == 0) return 0.0;
  return solid_.contains(x) ? solid_.distance(x) : 0.0;
}

WallLeakSample MeshWallMetrics::sample(const ParticleSet<3>& q) const {
  WallLeakSample out;
  if (!active()) return out;
  for (int a = 0; a < q.fluid_count; ++a) {
    const Vec<3> x = q.position.col(a);
    const bool outside = (x.array() < domain_min_.array()).any() || (x.array() > domain_max_.array()).any();
    const double d = outside ? 0.0 : depth(x);
    out.wall_penetration = std::max(out.wall_penetration, d);
    if (outside || d > 0.5 * r0_) ++out.leaked;
  }
  // A fibre is a rigid segment: points every r0 / 4 along it.
  for (const auto& fibre : q.fibres) {
    const Vec<3> a = q.position.col(fibre.first), b = q.position.col(fibre.second);
    const int samples = std::max(2, static_cast<int>(std::ceil(4.0 * (b - a).norm() / r0_)));
    for (int s = 1; s < samples; ++s)
      if (depth(a + (static_cast<double>(s) / samples) * (b - a)) > 0.5 * r0_) {
        ++out.fibres_crossing_walls;
        break;
      }
  }
  return out;
}

}  // namespace fibresph::postproc
