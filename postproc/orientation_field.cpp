#include "postproc/orientation_field.hpp"

#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>

namespace fibresph::postproc {

int GridSpec::locate(const Eigen::Vector3d& x) const {
  std::array<int, 3> i{0, 0, 0};
  for (int k = 0; k < dimension; ++k) {
    const double s = (x[k] - origin[k]) / cell;
    if (!(s >= 0.0) || s >= cells[k]) return -1;
    i[k] = static_cast<int>(s);
  }
  return i[0] + cells[0] * (i[1] + cells[1] * i[2]);
}

Eigen::Vector3d GridSpec::cell_centre(int index) const {
  const std::array<int, 3> i{index % cells[0], (index / cells[0]) % cells[1], index / (cells[0] * cells[1])};
  Eigen::Vector3d c = origin;
  for (int k = 0; k < dimension; ++k) c[k] += (i[k] + 0.5) * cell;
  return c;
}

GridSpec GridSpec::covering(int dimension, const Eigen::Vector3d& lower, const Eigen::Vector3d& upper, double cell) {
  GridSpec g;
  g.dimension = dimension;
  g.cell = cell;
  g.origin = lower;
  if (dimension == 2) g.origin[2] = 0.0;
  for (int k = 0; k < dimension; ++k)
    g.cells[k] = std::max(1, static_cast<int>(std::ceil((upper[k] - lower[k]) / cell - 1e-9)));
  return g;
}

OrientationStatistics orientation_statistics(int dimension, const std::vector<Eigen::Vector3d>& directions) {
  OrientationStatistics s;
  s.count = static_cast<int>(directions.size());
  if (s.count == 0) return s;
  for (const auto& p : directions) {
    s.tensor.noalias() += p * p.transpose();
    s.orientation_factor += p.cwiseAbs();
  }
  s.tensor /= s.count;
  s.orientation_factor /= s.count;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(s.tensor);
  const auto& lambda = eigen.eigenvalues();  // ascending
  s.principal_direction = eigen.eigenvectors().col(2);
  // A fibre has no head: point the principal direction into the upper half (x >= 0 on a tie), so
  // that neighbouring cells do not flip arbitrarily in ParaView's glyphs.
  const int lead = dimension == 2 ? 1 : 2;
  if (s.principal_direction[lead] < 0.0 || (s.principal_direction[lead] == 0.0 && s.principal_direction[0] < 0.0))
    s.principal_direction = -s.principal_direction;
  s.anisotropy = dimension == 2 ? lambda[2] - lambda[1] : 0.5 * (3.0 * lambda[2] - 1.0);
  return s;
}

OrientationField orientation_field(const FibreSet& fibres, const MixSample& mix, const GridSpec& grid) {
  OrientationField field;
  field.grid = grid;
  const int n = grid.count();
  std::vector<std::vector<Eigen::Vector3d>> directions(n);
  for (int i = 0; i < fibres.size(); ++i) {
    const int c = grid.locate(fibres.centre(i));
    if (c >= 0) directions[c].push_back(fibres.direction(i));
  }
  field.mix_volume.assign(n, 0.0);
  if (!mix.positions.empty()) {
    for (const auto& x : mix.positions) {
      const int c = grid.locate(x);
      if (c >= 0) field.mix_volume[c] += mix.particle_volume;
    }
  } else {
    field.mix_volume.assign(n, std::pow(grid.cell, grid.dimension));
  }
  field.cells.resize(n);
  field.fibre_volume_fraction.assign(n, std::numeric_limits<double>::quiet_NaN());
  for (int c = 0; c < n; ++c) {
    field.cells[c] = orientation_statistics(grid.dimension, directions[c]);
    if (field.mix_volume[c] > 0.0)
      field.fibre_volume_fraction[c] = field.cells[c].count * fibres.fibre_volume() / field.mix_volume[c];
  }
  return field;
}

}  // namespace fibresph::postproc
