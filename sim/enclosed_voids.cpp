#include "sim/enclosed_voids.hpp"

#include "sim/fluid_groups.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace fibresph {
namespace {

constexpr std::uint8_t empty = 0, occupied = 1, open_air = 2;

template <int D>
struct AirGrid {
  Vec<D> origin;
  double size;
  std::array<long, D> count{};
  long total = 1;

  AirGrid(const Domain<D>& domain, double r0, int margin) : size(r0) {
    origin = domain.lower - Vec<D>::Constant(margin * r0);
    for (int k = 0; k < D; ++k) {
      count[k] = static_cast<long>(std::ceil(domain.extent()[k] / r0)) + 2 * margin;
      total *= count[k];
    }
  }
  long index(const std::array<long, D>& c) const {
    long i = 0;
    for (int k = D - 1; k >= 0; --k) i = i * count[k] + c[k];
    return i;
  }
  std::array<long, D> cell(long i) const {
    std::array<long, D> c{};
    for (int k = 0; k < D; ++k) {
      c[k] = i % count[k];
      i /= count[k];
    }
    return c;
  }
  Vec<D> centre(const std::array<long, D>& c) const {
    Vec<D> x;
    for (int k = 0; k < D; ++k) x[k] = origin[k] + (c[k] + 0.5) * size;
    return x;
  }
  // Calls f(index) for every cell whose centre lies within radius of x.
  template <class F>
  void for_cells_near(const Vec<D>& x, double radius, F f) const {
    std::array<long, D> lo{}, hi{};
    for (int k = 0; k < D; ++k) {
      lo[k] = std::max(0L, static_cast<long>(std::floor((x[k] - radius - origin[k]) / size - 0.5)));
      hi[k] = std::min(count[k] - 1, static_cast<long>(std::ceil((x[k] + radius - origin[k]) / size - 0.5)));
      if (lo[k] > hi[k]) return;
    }
    std::array<long, D> c = lo;
    while (true) {
      if ((centre(c) - x).squaredNorm() <= radius * radius) f(index(c));
      int k = 0;
      while (k < D && ++c[k] > hi[k]) c[k] = lo[k], ++k;
      if (k == D) return;
    }
  }
};

}  // namespace

template <int D>
int EnclosedVoids<D>::classify(ParticleSet<D>& particles, const NeighbourList<D>& neighbours, const Domain<D>& domain,
                               double r0) {
  const int n = particles.fluid_count;
  particles.surface_pressure.setZero(n);
  bool any = false;
  for (int a = 0; a < n && !any; ++a) any = particles.free_surface[a] == open_surface;
  if (!any) return 0;
  const AirGrid<D> grid(domain, r0, 3);
  cell_.assign(grid.total, empty);
  const long count = static_cast<long>(particles.position.cols());
  for (long a = 0; a < count; ++a)
    grid.for_cells_near(particles.position.col(a), r0, [&](long i) { cell_[i] = occupied; });
  // Flood the open air in from the margin.
  queue_.clear();
  for (long i = 0; i < grid.total; ++i) {
    const auto c = grid.cell(i);
    bool edge = false;
    for (int k = 0; k < D; ++k) edge = edge || c[k] == 0 || c[k] == grid.count[k] - 1;
    if (edge && cell_[i] == empty) {
      cell_[i] = open_air;
      queue_.push_back(i);
    }
  }
  for (std::size_t head = 0; head < queue_.size(); ++head) {
    const auto c = grid.cell(queue_[head]);
    for (int k = 0; k < D; ++k)
      for (int step : {-1, 1}) {
        auto d = c;
        d[k] += step;
        if (d[k] < 0 || d[k] >= grid.count[k]) continue;
        const long j = grid.index(d);
        if (cell_[j] != empty) continue;
        cell_[j] = open_air;
        queue_.push_back(j);
      }
  }
  int enclosed = 0;
  for (int a = 0; a < n; ++a) {
    if (particles.free_surface[a] != open_surface) continue;
    bool open = false;
    grid.for_cells_near(particles.position.col(a), 3.0 * r0, [&](long i) { open = open || cell_[i] == open_air; });
    if (open) continue;
    particles.free_surface[a] = enclosed_surface;
    ++enclosed;
  }
  if (enclosed > 0) set_pocket_pressures(particles, neighbours);
  return enclosed;
}

template <int D>
void EnclosedVoids<D>::set_pocket_pressures(ParticleSet<D>& particles, const NeighbourList<D>& neighbours) {
  const int n = particles.fluid_count;
  const auto& flag = particles.free_surface;
  connected_groups(neighbours, n, pocket_, [&](int a) { return flag[a] == enclosed_surface; });
  auto root = [&](int a) { return pocket_[a]; };
  sum_.assign(n, 0.0);
  count_.assign(n, 0.0);
  for (int a = 0; a < n; ++a)
    if (flag[a] == enclosed_surface)
      for (int p = neighbours.begin(a); p < neighbours.end(a); ++p) {
        const int b = neighbours.neighbour(p);
        if (b >= n || flag[b] != interior_particle) continue;
        sum_[root(a)] += particles.pressure[b];
        count_[root(a)] += 1.0;
      }
  for (int a = 0; a < n; ++a)
    if (flag[a] == enclosed_surface) {
      const int r = root(a);
      particles.surface_pressure[a] = count_[r] > 0.0 ? sum_[r] / count_[r] : 0.0;
    }
}

template class EnclosedVoids<2>;
template class EnclosedVoids<3>;

}  // namespace fibresph
