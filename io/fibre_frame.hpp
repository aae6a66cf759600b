#pragma once
// What io/ writes about fibres: one line cell per fibre between its two end points (3 components,
// z = 0 in 2D) and cell arrays
//   direction     unit vector from the first end to the second (3 components),
//   angle         2D: degrees from the x axis in [0, 180); 3D: polar angle from the z axis and
//                 azimuth from the x axis in the x-y plane, degrees (2 components),
//   length_error  (L - L0) / L0,
//   fibre_id      the fibre's index.
#include <string>
#include <vector>

#include "io/particle_frame.hpp"
#include "sim/domain.hpp"

namespace fibresph::io {

struct FibreFrame {
  double time = 0.0;
  long step = 0;
  int fibres = 0;
  std::vector<double> ends;  // 6 per fibre: first end x y z, second end x y z
  std::vector<PointArray> cell_arrays;

  const PointArray* find(const std::string& name) const;
};

// A fibre across a periodic boundary is written whole: its second end at first end + bond.
template <int D>
FibreFrame make_fibre_frame(const ParticleSet<D>& particles, const Domain<D>& domain, double time, long step);

}  // namespace fibresph::io
