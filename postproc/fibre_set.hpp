#pragma once
// Fibres and mix as post-processing sees them: end points and particle positions read from a run
// folder (or handed over by a running simulation), always with 3 components (z = 0 in 2D).
#include <vector>

#include <Eigen/Core>

namespace fibresph::postproc {

struct FibreSet {
  int dimension = 2;
  std::vector<Eigen::Vector3d> first, second;  // the two ends of each fibre
  double length = 0.03;                       // L0 [m]
  double diameter = 0.0005;                   // [m]

  int size() const { return static_cast<int>(first.size()); }
  Eigen::Vector3d centre(int i) const { return 0.5 * (first[i] + second[i]); }
  Eigen::Vector3d direction(int i) const { return (second[i] - first[i]).normalized(); }
  // Steel volume of one fibre: pi d^2 / 4 L in 3D; the strip L d per unit depth in 2D, as the
  // scene's fibres.volume_fraction counts it.
  double fibre_volume() const {
    return dimension == 2 ? length * diameter : 0.25 * 3.14159265358979323846 * diameter * diameter * length;
  }
};

// The mix (fluid and fibre-end particles) at one time: each particle stands for r0^D of it.
struct MixSample {
  int dimension = 2;
  std::vector<Eigen::Vector3d> positions;
  double particle_volume = 0.0;  // r0^D [m^D]
};

}  // namespace fibresph::postproc
