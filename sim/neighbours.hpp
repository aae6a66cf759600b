#pragma once
// Neighbour pairs from a uniform grid of cells one kernel support wide, rebuilt once per step and
// shared by every sweep of that step. Only fluid particles own rows: boundary particles enter the
// sums as neighbours, never as the particle being updated.
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "sim/domain.hpp"
#include "sim/kernel.hpp"
#include "sim/particles.hpp"

namespace fibresph {

// Particles sorted into cells one support wide (sim/neighbours.cpp builds it).
template <int D>
struct CellGrid {
  Vec<D> origin;
  Vec<D> cell_size = Vec<D>::Ones();
  std::array<int, D> dims{};
  std::array<bool, D> periodic{};
  std::vector<int> cell_start;  // size cells + 1
  std::vector<int> sorted;      // particle indices ordered by cell
  VecArray<D> sorted_position;  // their positions in the same order: a cell's candidates sit together in memory

  long cell_count() const {
    long n = 1;
    for (int k = 0; k < D; ++k) n *= dims[k];
    return n;
  }
  std::array<int, D> coords(const Vec<D>& x) const {
    std::array<int, D> c{};
    for (int k = 0; k < D; ++k) {
      int ck = static_cast<int>(std::floor((x[k] - origin[k]) / cell_size[k]));
      if (periodic[k]) ck = ((ck % dims[k]) + dims[k]) % dims[k];
      c[k] = std::clamp(ck, 0, dims[k] - 1);
    }
    return c;
  }
  long linear(const std::array<int, D>& c) const {
    long id = 0;
    for (int k = D - 1; k >= 0; --k) id = id * dims[k] + c[k];
    return id;
  }
};

// One thread's pairs during a search: neighbour and x_a - x_b (D values each); the arrays only
// grow, so that a run of steady particle count allocates nothing here. A cache line each: the
// threads update their counts row by row.
template <int D>
struct alignas(64) PairBlockOf {
  std::vector<int> neighbour;
  std::vector<double> displacement;
  int size = 0;  // pairs held
  void reserve(int pairs) {
    if (static_cast<int>(neighbour.size()) >= pairs) return;
    const int grown = std::max(pairs, 2 * static_cast<int>(neighbour.size()));
    neighbour.resize(grown);
    displacement.resize(static_cast<std::size_t>(D) * grown);
  }
};

template <int D>
class NeighbourList {
 public:
  // The pairs within the support, and their geometry (r, W, grad W), at the positions given.
  void build(const ParticleSet<D>& particles, const Domain<D>& domain, const Kernel<D>& kernel);

  int rows() const { return static_cast<int>(offset_.size()) - 1; }
  int begin(int a) const { return offset_[a]; }
  int end(int a) const { return offset_[a + 1]; }
  int pair_count() const { return static_cast<int>(index_.size()); }

  int neighbour(int p) const { return index_[p]; }
  // x_a - x_b for pair p (minimum image), |x_a - x_b|, W_ab and grad_a W_ab = f * r.
  auto r(int p) const { return r_.col(p); }
  double distance(int p) const { return distance_[p]; }
  double w(int p) const { return w_[p]; }
  double f(int p) const { return f_[p]; }
  Vec<D> grad_w(int p) const { return f_[p] * r_.col(p); }

 private:
  std::vector<int> offset_{0};
  std::vector<int> index_;
  VecArray<D> r_;
  std::vector<double> distance_, w_, f_;
  // Kept between builds so that the search allocates nothing once the particle count is steady.
  CellGrid<D> grid_;
  std::vector<long> cell_of_;
  std::vector<int> fill_;
  std::vector<PairBlockOf<D>> blocks_;
};

}  // namespace fibresph
