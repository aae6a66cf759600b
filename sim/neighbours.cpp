#include "sim/neighbours.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace fibresph {

namespace {

// Fills grid (and its scratch cell_of / fill) for this step's positions; the arrays keep their
// storage from step to step, so a run of constant particle count allocates nothing here.
template <int D>
void make_grid(const ParticleSet<D>& particles, const Domain<D>& domain, double support, CellGrid<D>& grid,
               std::vector<long>& cell_of, std::vector<int>& fill) {
  grid.periodic = domain.periodic;
  const int n = particles.size();
  Vec<D> lo = domain.lower, hi = domain.upper;
  if (n > 0) {
    const Vec<D> pmin = particles.position.rowwise().minCoeff();
    const Vec<D> pmax = particles.position.rowwise().maxCoeff();
    for (int k = 0; k < D; ++k)
      if (!domain.periodic[k]) {
        lo[k] = std::min(lo[k], pmin[k]);
        hi[k] = std::max(hi[k], pmax[k]);
      }
  }
  grid.origin = lo;
  double cells = 1.0;
  for (int k = 0; k < D; ++k) {
    const double length = hi[k] - lo[k];
    if (!std::isfinite(length)) throw std::runtime_error("neighbour search: non-finite particle position");
    if (domain.periodic[k]) {
      // A whole number of cells, each at least one support wide, tiles the period exactly.
      grid.dims[k] = static_cast<int>(std::floor(length / support));
      if (grid.dims[k] < 1)
        throw std::runtime_error("neighbour search: periodic length shorter than the kernel support");
      grid.cell_size[k] = length / grid.dims[k];
    } else {
      grid.dims[k] = static_cast<int>(std::floor(length / support)) + 1;
      grid.cell_size[k] = support;
    }
    cells *= grid.dims[k];
  }
  if (cells > 4.0e8) throw std::runtime_error("neighbour search: particles spread over too many cells");
  const long ncell = grid.cell_count();
  cell_of.resize(n);
  grid.cell_start.assign(ncell + 1, 0);
  for (int i = 0; i < n; ++i) {
    cell_of[i] = grid.linear(grid.coords(particles.position.col(i)));
    ++grid.cell_start[cell_of[i] + 1];
  }
  for (long c = 0; c < ncell; ++c) grid.cell_start[c + 1] += grid.cell_start[c];
  grid.sorted.resize(n);
  fill.assign(grid.cell_start.begin(), grid.cell_start.end() - 1);
  for (int i = 0; i < n; ++i) grid.sorted[fill[cell_of[i]]++] = i;
  grid.sorted_position.resize(D, n);
  for (int s = 0; s < n; ++s) grid.sorted_position.col(s) = particles.position.col(grid.sorted[s]);
}

// Calls visit(first, last) for every run of slots [first, last) of grid.sorted in the 3^D cells
// around x (each cell once, also when a periodic axis has fewer than three cells). Cells are
// numbered with the first axis fastest, so the (up to) three cells along it that a non-periodic
// first axis gives are one contiguous run of slots: 3 runs in 2D, 9 in 3D.
template <int D, class Visit>
void for_each_candidate_run(const CellGrid<D>& grid, const Vec<D>& x, Visit&& visit) {
  const auto centre = grid.coords(x);
  std::array<std::array<int, 3>, D> axis_cells{};
  std::array<int, D> axis_count{};
  for (int k = 0; k < D; ++k) {
    int count = 0;
    for (int o = -1; o <= 1; ++o) {
      int c = centre[k] + o;
      if (grid.periodic[k]) {
        c = ((c % grid.dims[k]) + grid.dims[k]) % grid.dims[k];
      } else if (c < 0 || c >= grid.dims[k]) {
        continue;
      }
      bool seen = false;
      for (int s = 0; s < count; ++s) seen = seen || axis_cells[k][s] == c;
      if (!seen) axis_cells[k][count++] = c;
    }
    axis_count[k] = count;
  }
  // A periodic first axis may wrap: its cells are then taken one by one.
  const int runs = grid.periodic[0] ? axis_count[0] : 1;
  std::array<int, D> pick{};
  while (true) {
    std::array<int, D> c{};
    for (int k = 1; k < D; ++k) c[k] = axis_cells[k][pick[k]];
    for (int run = 0; run < runs; ++run) {
      c[0] = axis_cells[0][run];
      const long first = grid.linear(c);
      const long last = grid.periodic[0] ? first : first + axis_count[0] - 1;
      if (grid.cell_start[first] < grid.cell_start[last + 1]) visit(grid.cell_start[first], grid.cell_start[last + 1]);
    }
    int k = 1;
    while (k < D && ++pick[k] == axis_count[k]) pick[k++] = 0;
    if (k == D) break;
  }
}

// One row's pairs: neighbour and x_a - x_b (D values each) of every candidate within the support,
// appended to block; returns their number. Each candidate is written and the count advanced only
// for one within the support: about a third of the candidates are, in no order a branch could
// learn, and the mispredicted branch cost more than the stores it saves.
template <int D, bool Periodic>
int find_row(int a, const ParticleSet<D>& particles, const Domain<D>& domain, const CellGrid<D>& grid,
             double support2, PairBlockOf<D>& block) {
  const Vec<D> xa = particles.position.col(a);
  const double* sorted_x = grid.sorted_position.data();
  const int* sorted = grid.sorted.data();
  int count = 0;
  for_each_candidate_run(grid, xa, [&](int first, int last) {
    block.reserve(block.size + count + (last - first));
    int* neighbour = block.neighbour.data() + block.size;
    double* displacement = block.displacement.data() + static_cast<std::size_t>(D) * block.size;
    for (int s = first; s < last; ++s) {
      Vec<D> d;
      if constexpr (Periodic) {
        d = domain.displacement(xa, grid.sorted_position.col(s));
      } else {
        for (int k = 0; k < D; ++k) d[k] = xa[k] - sorted_x[static_cast<std::size_t>(D) * s + k];
      }
      const int b = sorted[s];
      neighbour[count] = b;
      for (int k = 0; k < D; ++k) displacement[static_cast<std::size_t>(D) * count + k] = d[k];
      count += static_cast<int>(d.squaredNorm() < support2) & static_cast<int>(b != a);
    }
  });
  block.size += count;
  return count;
}

}  // namespace

// One search pass: each thread walks a contiguous block of rows and keeps its pairs (neighbour
// and x_a - x_b) in its own buffer; the rows' counts give the offsets, and each thread then copies
// its block into place, evaluating r, W and the gradient factor. A row's pairs come in the
// candidates' order, as a search that counts first and fills second would give them, without
// visiting every candidate twice as that search does.
template <int D>
void NeighbourList<D>::build(const ParticleSet<D>& particles, const Domain<D>& domain,
                             const Kernel<D>& kernel) {
  const double support = kernel.support();
  const double support2 = support * support;
  make_grid(particles, domain, support, grid_, cell_of_, fill_);
  const auto& grid = grid_;
  const int rows = particles.fluid_count;
  offset_.assign(rows + 1, 0);
  blocks_.resize(omp_get_max_threads());

#pragma omp parallel
  {
    const int threads = omp_get_num_threads(), t = omp_get_thread_num();
    const int first = static_cast<int>(static_cast<long>(rows) * t / threads);
    const int last = static_cast<int>(static_cast<long>(rows) * (t + 1) / threads);
    PairBlockOf<D>& block = blocks_[t];
    block.size = 0;
    const bool periodic = std::any_of(domain.periodic.begin(), domain.periodic.end(), [](bool p) { return p; });
    for (int a = first; a < last; ++a)
      offset_[a + 1] = periodic ? find_row<D, true>(a, particles, domain, grid, support2, block)
                                : find_row<D, false>(a, particles, domain, grid, support2, block);
#pragma omp barrier
#pragma omp single
    {
      for (int a = 0; a < rows; ++a) offset_[a + 1] += offset_[a];
      const int pairs = offset_[rows];
      index_.resize(pairs);
      r_.resize(D, pairs);
      distance_.resize(pairs);
      w_.resize(pairs);
      f_.resize(pairs);
    }
    const int start = offset_[first];
    const int count = block.size;
    for (int i = 0; i < count; ++i) {
      const int p = start + i;
      const Vec<D> d = Eigen::Map<const Vec<D>>(block.displacement.data() + static_cast<std::size_t>(D) * i);
      const double r = std::sqrt(d.squaredNorm());
      index_[p] = block.neighbour[i];
      r_.col(p) = d;
      distance_[p] = r;
      w_[p] = kernel.value(r);
      f_[p] = kernel.gradient_factor(r);
    }
  }
}

template class NeighbourList<2>;
template class NeighbourList<3>;

}  // namespace fibresph
