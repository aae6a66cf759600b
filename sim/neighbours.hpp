#pragma once
// Neighbour pairs from a uniform grid of cells one kernel support wide, rebuilt once per step and
// shared by every sweep of that step. Only fluid particles own rows: boundary particles enter the
// sums as neighbours, never as the particle being updated.
#include <vector>

#include "sim/domain.hpp"
#include "sim/kernel.hpp"
#include "sim/particles.hpp"

namespace fibresph {

template <int D>
class NeighbourList {
 public:
  void build(const ParticleSet<D>& particles, const Domain<D>& domain, const Kernel<D>& kernel);
  // Recomputes r, w, f for the same pairs after particles moved a little (particle shifting).
  void refresh_geometry(const ParticleSet<D>& particles, const Domain<D>& domain,
                        const Kernel<D>& kernel);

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
};

}  // namespace fibresph
