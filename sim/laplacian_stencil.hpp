#pragma once
// The one SPH Laplacian of the PPE (paper eq. 9) and of the viscous term (eq. 5), Morris, Fox & Zhu
// 1997 and Cummins & Rudman 1999:
//   lap f_a = sum_b V_b w_ab (f_b - f_a),   w_ab = c 2 (-F_ab) r_ab^2 / (r_ab^2 + eps^2),
// with grad W_ab = F_ab r_ab, eps^2 = 0.01 h^2 (it keeps w finite as r -> 0), and c the lattice
// normalisation (sim/kernel.hpp laplacian_normalisation) that makes the sum exact for a quadratic
// f on the seeded lattice. The PPE weighs a pair by V_a V_b w_ab, the viscous term by
// m_b mu_ab w_ab / (rho_a rho_b). Where a free surface or a wall truncates the support,
// s_a = sum_b V_b w_ab r_ab is what the sum misses of a linear field (lap f_a + s_a . grad f_a = 0),
// the PPE's deferred correction.
#include "sim/kernel.hpp"
#include "sim/neighbours.hpp"

namespace fibresph {

template <int D>
class LaplacianStencil {
 public:
  LaplacianStencil(const Kernel<D>& kernel, double r0)
      : eps2_(0.01 * kernel.h() * kernel.h()), normalisation_(laplacian_normalisation(kernel, r0, eps2_)) {}

  // w_ab of pair p.
  double weight(const NeighbourList<D>& neighbours, int p) const {
    const double r2 = neighbours.distance(p) * neighbours.distance(p);
    return normalisation_ * 2.0 * (-neighbours.f(p)) * r2 / (r2 + eps2_);
  }

 private:
  double eps2_;
  double normalisation_;
};

}  // namespace fibresph
