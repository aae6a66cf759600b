#pragma once
// Density invariance (Asai, Aly, Sonoda & Sakai 2012, J. Appl. Math. 2012:139583): a projection
// that only makes u divergence-free lets the particles' packing drift, so a free-surface body
// slowly loses volume (the slumped heap lost 13 % of its area; docs/validation.md). The PPE's
// source gains a relaxation towards the rest packing,
//   div u_a = (c_a - 1) / tau,   c_a = sum_b V_b W_ab / c_0,
// c_0 being the same sum on the rest lattice of spacing r0: a compressed packing (c_a > 1)
// expands with the relaxation time tau. Asai et al. relax by a fraction of the error per step
// (1 / tau = gamma / dt); a rate instead keeps the velocity it adds, (c - 1) r0 / tau, the same
// when a step is cut short to land on a frame (per step, a 1e-4 s step threw the settled heap's
// speed up tenfold). The rate is capped at 1 / (2 dt), half the error per step. Where a's
// support is truncated by a free surface, c_a < 1 says nothing about the packing, so there only
// compression counts.
#include <algorithm>
#include <vector>

#include <Eigen/Core>

#include "sim/kernel.hpp"
#include "sim/neighbours.hpp"
#include "sim/particles.hpp"

namespace fibresph {

template <int D>
class VolumeCorrection {
 public:
  // relaxation_time: tau [s]; 0 = off (measured only).
  VolumeCorrection(const Kernel<D>& kernel, double r0, double relaxation_time);

  bool enabled() const { return relaxation_time_ > 0.0; }

  // c_a for every fluid particle (1 on the rest lattice), from the step's neighbour list, and
  // whether a's support is full (neither a nor a fluid neighbour is on the free surface).
  void measure(const ParticleSet<D>& particles, const NeighbourList<D>& neighbours, const Eigen::VectorXd& volume);

  // The divergence the PPE row of fluid particle a aims at (0 when off).
  double target_divergence(int a, double dt) const {
    if (!enabled()) return 0.0;
    const double error = compression_[a] - 1.0;
    return full_[a] || error > 0.0 ? error / std::max(relaxation_time_, 2.0 * dt) : 0.0;
  }

  // The mix's volume as its packing says, relative to the sum of its particle volumes, minus 1:
  // full-support particles count V_a / c_a, the others V_a (negative = volume lost).
  double volume_drift(const Eigen::VectorXd& volume, int fluid_count) const;

 private:
  double relaxation_time_;
  double self_;      // W(0)
  double lattice_;   // c_0
  Eigen::VectorXd compression_;
  std::vector<char> full_;
};

}  // namespace fibresph
