#include "sim/kinematics.hpp"

#include <Eigen/LU>

#include "sim/step_context.hpp"

namespace fibresph {

template <int D>
void KernelCorrection<D>::compute(const NeighbourList<D>& neighbours, const Eigen::VectorXd& volume,
                                  bool enabled) {
  const int rows = neighbours.rows();
  matrix.resize(rows);
  position_divergence.resize(rows);
#pragma omp parallel for schedule(static)
  for (int a = 0; a < rows; ++a) {
    Mat<D> m = Mat<D>::Zero();
    for (int p = neighbours.begin(a); p < neighbours.end(a); ++p) {
      const int b = neighbours.neighbour(p);
      // grad_a W_ab (x_b - x_a)^T = f r_ab (-r_ab)^T
      m.noalias() -= volume[b] * neighbours.f(p) * neighbours.r(p) * neighbours.r(p).transpose();
    }
    position_divergence[a] = m.trace();
    // Near-empty supports (splashes) make M singular: keep the plain gradient there.
    const double det = m.determinant();
    matrix[a] = (enabled && det > 0.05) ? Mat<D>(m.inverse()) : Mat<D>::Identity();
  }
}

template <int D>
void velocity_gradient(const StepContext<D>& step, const VecArray<D>& velocity, std::vector<Mat<D>>& gradient) {
  const auto& neighbours = step.neighbours;
  const auto& walls = step.walls;
  const auto& volume = step.volume;
  const int fluid_count = step.fluid_count();
  const int rows = neighbours.rows();
  gradient.resize(rows);
#pragma omp parallel for schedule(static)
  for (int a = 0; a < rows; ++a) {
    const Vec<D> ua = velocity.col(a);
    Mat<D> g = Mat<D>::Zero();
    for (int p = neighbours.begin(a); p < neighbours.end(a); ++p) {
      const int b = neighbours.neighbour(p);
      const Vec<D> du = b < fluid_count ? Vec<D>(velocity.col(b) - ua)
                                        : Vec<D>(-walls.viscous_difference(b, neighbours.r(p), a, ua));
      g.noalias() += volume[b] * du * neighbours.grad_w(p).transpose();
    }
    gradient[a] = g * step.correction.matrix[a].transpose();
  }
}

template struct KernelCorrection<2>;
template struct KernelCorrection<3>;
template void velocity_gradient<2>(const StepContext<2>&, const VecArray<2>&, std::vector<Mat<2>>&);
template void velocity_gradient<3>(const StepContext<3>&, const VecArray<3>&, std::vector<Mat<3>>&);

}  // namespace fibresph
