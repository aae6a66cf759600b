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
  if (!fibres.empty()) {
    fibre_force = VecArray<D>::Zero(D, fluid_count);
    fibre_id.assign(fluid_count, -1);
    for (std::size_t f = 0; f < fibres.size(); ++f)
      fibre_id[fibres[f].first] = fibre_id[fibres[f].second] = static_cast<int>(f);
  }
}

template <int D>
int ParticleSet<D>::remove_wall_particles(int wall) {
  const int n = fluid_count, nb = boundary_count();
  int kept = 0;
  for (int k = 0; k < nb; ++k) {
    if (wall_index[k] == wall) continue;
    const int from = n + k, to = n + kept;
    position.col(to) = position.col(from);
    velocity.col(to) = velocity.col(from);
    mass[to] = mass[from];
    density[to] = density[from];
    pressure[to] = pressure[from];
    kind[to] = kind[from];
    wall_normal.col(kept) = wall_normal.col(k);
    wall_depth[kept] = wall_depth[k];
    wall_index[kept] = wall_index[k];
    ++kept;
  }
  const int total = n + kept;
  position.conservativeResize(D, total);
  velocity.conservativeResize(D, total);
  mass.conservativeResize(total);
  density.conservativeResize(total);
  pressure.conservativeResize(total);
  kind.resize(total);
  wall_normal.conservativeResize(D, kept);
  wall_depth.conservativeResize(kept);
  wall_index.resize(kept);
  return nb - kept;
}

template struct ParticleSet<2>;
template struct ParticleSet<3>;

}  // namespace fibresph
