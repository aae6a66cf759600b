#pragma once
// Kernel-gradient correction and the velocity gradient. The correction matrix L_a makes the SPH
// gradient exact for linear fields (Bonet & Lok 1999; used by Lind et al. 2012):
//   M_a = sum_b V_b grad_a W_ab (x_b - x_a)^T,   grad f_a = M_a^-1 sum_b V_b (f_b - f_a) grad_a W_ab.
// Its trace is the position divergence div r of Lind et al. (2 in 2D, 3 in 3D with full support),
// which flags free-surface particles.
#include <vector>

#include "sim/neighbours.hpp"
#include "sim/particles.hpp"
#include "sim/walls.hpp"

namespace fibresph {

template <int D>
struct KernelCorrection {
  std::vector<Mat<D>> matrix;          // L_a (identity when the correction is off)
  Eigen::VectorXd position_divergence; // div r = tr M_a

  void compute(const NeighbourList<D>& neighbours, const Eigen::VectorXd& volume, bool enabled);
  Vec<D> corrected_gradient(int a, int pair, const NeighbourList<D>& neighbours) const {
    return matrix[a] * neighbours.grad_w(pair);
  }
};

template <int D>
struct StepContext;  // sim/step_context.hpp

// G_a = du_i/dx_j of fluid particle a, with wall ghosts for boundary neighbours.
template <int D>
void velocity_gradient(const StepContext<D>& step, const VecArray<D>& velocity, std::vector<Mat<D>>& gradient);

// gd = sqrt(2 D:D), D = (G + G^T) / 2.
template <int D>
double shear_rate(const Mat<D>& gradient) {
  const Mat<D> strain = 0.5 * (gradient + gradient.transpose());
  return std::sqrt(2.0 * strain.squaredNorm());
}

}  // namespace fibresph
