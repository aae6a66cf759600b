#pragma once
// Fickian particle shifting (Lind, Xu, Stansby & Rogers 2012), applied after the position update:
//   dr_a = -D grad C_a,  C_a = sum_b V_b W_ab,  D = A h |u_a| dt,  |dr_a| <= shifting_max r0,
// only the tangential part on free-surface particles, nothing in unyielded plugs (it would make
// rigid regions creep), and the velocity carried along: u_a += grad u_a . dr_a.
#include <vector>

#include "sim/neighbours.hpp"
#include "sim/settings.hpp"

namespace fibresph {

template <int D>
void shift_particles(ParticleSet<D>& particles, const NeighbourList<D>& neighbours,
                     const SimulationSettings<D>& settings, const Kernel<D>& kernel,
                     const Eigen::VectorXd& volume, const std::vector<Mat<D>>& velocity_gradient,
                     double dt);

}  // namespace fibresph
