#include "io/fibre_frame.hpp"

#include <algorithm>
#include <cmath>

namespace fibresph::io {

namespace {
constexpr double degrees = 180.0 / 3.14159265358979323846;
}

const PointArray* FibreFrame::find(const std::string& name) const {
  for (const auto& a : cell_arrays)
    if (a.name == name) return &a;
  return nullptr;
}

template <int D>
FibreFrame make_fibre_frame(const ParticleSet<D>& particles, const Domain<D>& domain, double time, long step) {
  FibreFrame frame;
  const int count = static_cast<int>(particles.fibres.size());
  frame.time = time;
  frame.step = step;
  frame.fibres = count;
  frame.ends.assign(6 * count, 0.0);
  PointArray direction{"direction", 3, std::vector<double>(3 * count, 0.0)};
  PointArray angle{"angle", D == 2 ? 1 : 2, std::vector<double>((D == 2 ? 1 : 2) * count, 0.0)};
  PointArray error{"length_error", 1, std::vector<double>(count)};
  PointArray id{"fibre_id", 1, std::vector<double>(count)};
  for (int f = 0; f < count; ++f) {
    const FibrePair& fibre = particles.fibres[f];
    const Vec<D> a = particles.position.col(fibre.first);
    const Vec<D> b = a + domain.displacement(particles.position.col(fibre.second), a);
    const Vec<D> e = (b - a).normalized();
    for (int k = 0; k < D; ++k) {
      frame.ends[6 * f + k] = a[k];
      frame.ends[6 * f + 3 + k] = b[k];
      direction.values[3 * f + k] = e[k];
    }
    if constexpr (D == 2) {
      double phi = std::atan2(e[1], e[0]) * degrees;
      if (phi < 0.0) phi += 180.0;  // a fibre has no head
      if (phi >= 180.0) phi -= 180.0;
      angle.values[f] = phi;
    } else {
      angle.values[2 * f] = std::acos(std::clamp(e[2], -1.0, 1.0)) * degrees;
      angle.values[2 * f + 1] = std::atan2(e[1], e[0]) * degrees;
    }
    error.values[f] = ((b - a).norm() - fibre.length) / fibre.length;
    id.values[f] = f;
  }
  frame.cell_arrays = {direction, angle, error, id};
  return frame;
}

template FibreFrame make_fibre_frame<2>(const ParticleSet<2>&, const Domain<2>&, double, long);
template FibreFrame make_fibre_frame<3>(const ParticleSet<3>&, const Domain<3>&, double, long);

}  // namespace fibresph::io
