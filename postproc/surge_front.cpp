#include "postproc/surge_front.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>

namespace fibresph::postproc {

template <int D>
double surge_front(const VecArray<D>& x, int axis, double r0, int min_neighbours) {
  // Bucket particles in cells of 1.5 r0 and count neighbours within 1.5 r0.
  const double cell = 1.5 * r0;
  auto key = [&](const Vec<D>& p) {
    long k = 0;
    for (int d = 0; d < D; ++d) k = k * 1000003 + static_cast<long>(std::floor(p[d] / cell));
    return k;
  };
  std::unordered_multimap<long, int> buckets;
  for (int i = 0; i < x.cols(); ++i) buckets.emplace(key(x.col(i)), i);
  double front = -1e300;
  for (int i = 0; i < x.cols(); ++i) {
    if (x(axis, i) <= front) continue;
    int count = 0;
    const Vec<D> p = x.col(i);
    std::array<int, D> o{};
    o.fill(-1);
    while (true) {
      Vec<D> q = p;
      for (int d = 0; d < D; ++d) q[d] += o[d] * cell;
      auto range = buckets.equal_range(key(q));
      for (auto it = range.first; it != range.second; ++it)
        if (it->second != i && (x.col(it->second) - p).norm() < cell) ++count;
      int d = 0;
      while (d < D && ++o[d] > 1) o[d++] = -1;
      if (d == D) break;
    }
    if (count >= min_neighbours) front = x(axis, i);
  }
  return front;
}

const std::vector<std::pair<double, double>>& martin_moyce_front() {
  static const std::vector<std::pair<double, double>> data = {
      {0.0, 1.00},  {0.41, 1.11}, {0.84, 1.22}, {1.19, 1.44}, {1.43, 1.67}, {1.63, 1.89},
      {1.82, 2.11}, {1.97, 2.33}, {2.20, 2.56}, {2.32, 2.78}, {2.50, 3.00}, {2.64, 3.22},
      {2.82, 3.44}, {2.96, 3.67}, {3.11, 3.89}, {3.33, 4.11}};
  return data;
}

double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
  if (x.empty()) return 0.0;
  if (at <= x.front()) return y.front();
  if (at >= x.back()) return y.back();
  const auto it = std::upper_bound(x.begin(), x.end(), at);
  const std::size_t i = static_cast<std::size_t>(it - x.begin());
  const double w = (at - x[i - 1]) / (x[i] - x[i - 1]);
  return (1 - w) * y[i - 1] + w * y[i];
}

template double surge_front<2>(const VecArray<2>&, int, double, int);
template double surge_front<3>(const VecArray<3>&, int, double, int);

}  // namespace fibresph::postproc
