#include "sim/particles.hpp"

namespace fibresph {

const char* to_string(ParticleKind kind) {
  switch (kind) {
    case ParticleKind::fluid: return "fluid";
    case ParticleKind::wall: return "wall";
    case ParticleKind::dummy: return "dummy";
    case ParticleKind::fibre: return "fibre";
  }
  return "unknown";
}

template <int D>
void ParticleSet<D>::finalise() {
  const int n = size();
  if (velocity.cols() != n) velocity = VecArray<D>::Zero(D, n);
  if (pressure.size() != n) pressure = Eigen::VectorXd::Zero(n);
  shear_rate = Eigen::VectorXd::Zero(fluid_count);
  effective_viscosity = Eigen::VectorXd::Zero(fluid_count);
  free_surface.assign(fluid_count, 0);
  pressure_gradient = VecArray<D>::Zero(D, fluid_count);
}

template struct ParticleSet<2>;
template struct ParticleSet<3>;

}  // namespace fibresph
