#include "sim/shifting.hpp"

namespace fibresph {

template <int D>
void shift_particles(ParticleSet<D>& particles, const NeighbourList<D>& neighbours,
                     const SimulationSettings<D>& settings, const Kernel<D>& kernel,
                     const Eigen::VectorXd& volume, const std::vector<Mat<D>>& velocity_gradient,
                     double dt) {
  const int n = particles.fluid_count;
  const double cap = settings.shifting_max * settings.r0;
  const double h = settings.h();
  const bool with_gradient =
      settings.shifting_velocity_correction && velocity_gradient.size() == static_cast<std::size_t>(n);
  VecArray<D> shift = VecArray<D>::Zero(D, n);
#pragma omp parallel for schedule(static)
  for (int a = 0; a < n; ++a) {
    if (settings.rheology.unyielded(particles.shear_rate[a])) continue;
    // Fibre ends are material points of a rigid body: shifting would move them through the mix.
    if (!particles.fibre_id.empty() && particles.fibre_id[a] >= 0) continue;
    if (!particles.inclusion_id.empty() && particles.inclusion_id[a] >= 0) continue;  // so are an inclusion's
    // grad C at the moved positions, over the pairs the step's search found: computed here
    // rather than by refreshing the pairs' stored geometry, which nothing after the shift reads.
    const Vec<D> xa = particles.position.col(a);
    Vec<D> grad_c = Vec<D>::Zero();
    for (int p = neighbours.begin(a); p < neighbours.end(a); ++p) {
      const int b = neighbours.neighbour(p);
      const Vec<D> d = settings.domain.displacement(xa, particles.position.col(b));
      grad_c += volume[b] * (kernel.gradient_factor(d.norm()) * d);
    }
    const double diffusivity = settings.shifting_coefficient * h * particles.velocity.col(a).norm() * dt;
    Vec<D> dr = -diffusivity * grad_c;
    if (particles.free_surface[a] && grad_c.squaredNorm() > 0.0) {
      const Vec<D> normal = grad_c.normalized();
      dr -= dr.dot(normal) * normal;
    }
    const double length = dr.norm();
    if (length > cap) dr *= cap / length;
    shift.col(a) = dr;
  }
#pragma omp parallel for schedule(static)
  for (int a = 0; a < n; ++a) {
    particles.position.col(a) += shift.col(a);
    settings.domain.wrap(particles.position.col(a));
    if (with_gradient) particles.velocity.col(a) += velocity_gradient[a] * shift.col(a);
  }
}

template void shift_particles<2>(ParticleSet<2>&, const NeighbourList<2>&, const SimulationSettings<2>&,
                                 const Kernel<2>&, const Eigen::VectorXd&, const std::vector<Mat<2>>&, double);
template void shift_particles<3>(ParticleSet<3>&, const NeighbourList<3>&, const SimulationSettings<3>&,
                                 const Kernel<3>&, const Eigen::VectorXd&, const std::vector<Mat<3>>&, double);

}  // namespace fibresph
