#pragma once
// The velocity gradient of sim/kinematics.hpp as sparse matrices over the fluid particles'
// velocities (unknown D a + k), for an exact-yield formulation (sim/yield_formulation/):
//   D_a(u) = dev sym G_a = B_a u + d_a       (T = D^2 entries per particle, (i, j) at T a + D i + j)
//   div u_a = tr G_a      = C_a u + c_a
// G_a = sum_b V_b (u_b - u_a) (L_a grad_a W_ab)^T with the wall ghosts u_b - u_a = -G_ab (u_a - u_w)
// (sim/walls.hpp), lagged from u_n as the implicit viscous system's, so the offsets d and c are a
// moving wall's part. Exact for a linear velocity field where the support is full (the kernel
// correction), and B^T V, the discrete divergence of a stress, conserves momentum between mix
// particles: B of a uniform translation is zero.
#include <vector>

#include "sim/linear_solver.hpp"
#include "sim/step_context.hpp"

namespace fibresph {

template <int D>
struct StrainOperator {
  static constexpr int T = D * D;
  SparseMatrix strain;          // B: (T n) x (D n)
  Eigen::VectorXd wall_strain;  // d
  SparseMatrix divergence;      // C: n x (D n), rows only where held_divergence[a]
  Eigen::VectorXd wall_divergence;  // c

  // held_divergence (fluid count, or empty for every particle): the rows of C to fill.
  void assemble(const StepContext<D>& step, const std::vector<char>& held_divergence);

  // Entry (i, j) of particle a's tensor in a vector of T per particle, and back.
  static Mat<D> tensor(const Eigen::VectorXd& v, int a) {
    return Eigen::Map<const Mat<D>>(v.data() + T * a).transpose();
  }
  static void set_tensor(Eigen::VectorXd& v, int a, const Mat<D>& m) { Eigen::Map<Mat<D>>(v.data() + T * a) = m.transpose(); }
};

}  // namespace fibresph
