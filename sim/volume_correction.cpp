#include "sim/volume_correction.hpp"

#include <cmath>

namespace fibresph {

template <int D>
VolumeCorrection<D>::VolumeCorrection(const Kernel<D>& kernel, double r0, double relaxation_time)
    : relaxation_time_(relaxation_time), self_(kernel.value(0.0)) {
  double sum = 0.0;
  for_each_lattice_point<D>(r0, kernel.support(), [&](double r2) { sum += kernel.value(std::sqrt(r2)); });
  lattice_ = std::pow(r0, D) * sum;
}

template <int D>
void VolumeCorrection<D>::measure(const ParticleSet<D>& particles, const NeighbourList<D>& neighbours,
                                  const Eigen::VectorXd& volume) {
  const int n = particles.fluid_count;
  compression_.resize(n);
  full_.assign(n, 0);
#pragma omp parallel for schedule(static)
  for (int a = 0; a < n; ++a) {
    double sum = volume[a] * self_;
    bool full = !particles.free_surface[a];
    for (int p = neighbours.begin(a); p < neighbours.end(a); ++p) {
      const int b = neighbours.neighbour(p);
      sum += volume[b] * neighbours.w(p);
      if (b < n && particles.free_surface[b]) full = false;
    }
    compression_[a] = sum / lattice_;
    full_[a] = full;
  }
}

template <int D>
double VolumeCorrection<D>::volume_drift(const Eigen::VectorXd& volume, int fluid_count) const {
  if (compression_.size() != fluid_count) return 0.0;
  double packed = 0.0, nominal = 0.0;
  for (int a = 0; a < fluid_count; ++a) {
    nominal += volume[a];
    packed += full_[a] ? volume[a] / compression_[a] : volume[a];
  }
  return nominal > 0.0 ? packed / nominal - 1.0 : 0.0;
}

template class VolumeCorrection<2>;
template class VolumeCorrection<3>;

}  // namespace fibresph
