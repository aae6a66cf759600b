#pragma once
// The simulation box: bounds, which axes are periodic, and the minimum-image displacement.
#include <array>
#include <cmath>

#include "sim/vec.hpp"

namespace fibresph {

template <int D>
struct Domain {
  Vec<D> lower = Vec<D>::Zero();
  Vec<D> upper = Vec<D>::Ones();
  std::array<bool, D> periodic{};

  Vec<D> extent() const { return upper - lower; }

  // x_a - x_b, wrapped to the nearest periodic image.
  Vec<D> displacement(const Vec<D>& xa, const Vec<D>& xb) const {
    Vec<D> d = xa - xb;
    for (int k = 0; k < D; ++k)
      if (periodic[k]) {
        const double length = upper[k] - lower[k];
        d[k] -= length * std::round(d[k] / length);
      }
    return d;
  }

  // Brings a position back into the box along periodic axes.
  void wrap(Eigen::Ref<Vec<D>> x) const {
    for (int k = 0; k < D; ++k)
      if (periodic[k]) {
        const double length = upper[k] - lower[k];
        x[k] = lower[k] + (x[k] - lower[k]) - length * std::floor((x[k] - lower[k]) / length);
      }
  }

  bool contains(const Vec<D>& x) const {
    for (int k = 0; k < D; ++k)
      if (!periodic[k] && (x[k] < lower[k] || x[k] > upper[k])) return false;
    return true;
  }
};

}  // namespace fibresph
