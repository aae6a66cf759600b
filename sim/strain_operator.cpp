#include "sim/strain_operator.hpp"

#include <array>

namespace fibresph {
namespace {

Mat<2> deviatoric(const Mat<2>& g) { return 0.5 * (g + g.transpose()) - 0.5 * g.trace() * Mat<2>::Identity(); }
Mat<3> deviatoric(const Mat<3>& g) { return 0.5 * (g + g.transpose()) - (g.trace() / 3.0) * Mat<3>::Identity(); }

}  // namespace

template <int D>
void StrainOperator<D>::assemble(const StepContext<D>& step, const std::vector<char>& held_divergence) {
  const auto& particles = step.particles;
  const auto& neighbours = step.neighbours;
  const int n = step.fluid_count();
  std::vector<Eigen::Triplet<double>> b_entries, c_entries;
  wall_strain.setZero(T * n);
  wall_divergence.setZero(n);
  // One column c of G_a: derivative[k](i, j) = dG_ij / du_ck, into the rows of dev sym G_a.
  auto add = [&](int a, int c, const std::array<Mat<D>, D>& derivative) {
    for (int k = 0; k < D; ++k) {
      const Mat<D> d = deviatoric(derivative[k]);
      for (int i = 0; i < D; ++i)
        for (int j = 0; j < D; ++j)
          if (d(i, j) != 0.0) b_entries.emplace_back(T * a + D * i + j, D * c + k, d(i, j));
      if (held_divergence.empty() || held_divergence[a]) c_entries.emplace_back(a, D * c + k, derivative[k].trace());
    }
  };
  for (int a = 0; a < n; ++a) {
    std::array<Mat<D>, D> self;
    for (auto& m : self) m.setZero();
    Mat<D> wall = Mat<D>::Zero();
    for (int p = neighbours.begin(a); p < neighbours.end(a); ++p) {
      const int b = neighbours.neighbour(p);
      const Vec<D> h = step.volume[b] * step.correction.corrected_gradient(a, p, neighbours);
      if (b < n) {  // G_a += (u_b - u_a) h^T
        std::array<Mat<D>, D> other;
        for (int k = 0; k < D; ++k) {
          other[k].setZero();
          other[k].row(k) = h.transpose();
          self[k].row(k) -= h.transpose();
        }
        add(a, b, other);
      } else {  // u_b - u_a = -G_ab (u_a - u_w)
        const Mat<D> ghost = step.walls.ghost_matrix(b, neighbours.r(p), a, particles.velocity.col(a));
        for (int k = 0; k < D; ++k) self[k] -= ghost.col(k) * h.transpose();
        wall += (ghost * step.walls.wall(b).velocity) * h.transpose();
      }
    }
    add(a, a, self);
    set_tensor(wall_strain, a, deviatoric(wall));
    if (held_divergence.empty() || held_divergence[a]) wall_divergence[a] = wall.trace();
  }
  strain.resize(T * n, D * n);
  strain.setFromTriplets(b_entries.begin(), b_entries.end());
  divergence.resize(n, D * n);
  divergence.setFromTriplets(c_entries.begin(), c_entries.end());
}

template struct StrainOperator<2>;
template struct StrainOperator<3>;

}  // namespace fibresph
