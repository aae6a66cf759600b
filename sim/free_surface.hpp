#pragma once
// Which mix particles are on the free surface, where the PPE holds p = 0 (paper section 2.2):
// those whose position divergence div r = tr M_a (sim/kinematics.hpp) is below a threshold (Lind,
// Xu, Stansby & Rogers 2012: 1.5 in 2D, 2.4 in 3D, against 2 and 3 with a full support). With a
// hysteresis band a particle enters the surface below the threshold and leaves it only above the
// threshold plus the band. Without one, a particle of a mix at rest whose div r sits at the
// threshold flips between p = 0 and an unknown every few steps as the mix creeps by 1e-5 m/s, and
// each flip kicks the mix around it at about g dt: in the paper's square casting, to an rms speed
// of 3 mm/s, three times the rest criterion (docs/validation.md, "Arrest and volume").
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace fibresph {

// Values of ParticleSet::free_surface.
constexpr std::uint8_t interior_particle = 0, open_surface = 1, enclosed_surface = 2;

// The flags of the first `count` particles from their div r and their flags of the step before
// (any non-interior flag counts as surface); the first step, from all-interior flags, is the plain
// threshold's. Returns the number on the surface.
inline int mark_free_surface(const Eigen::VectorXd& position_divergence, int count, double threshold, double hysteresis,
                             std::vector<std::uint8_t>& flags) {
  const double leave = threshold + hysteresis;
  int surface = 0;
  for (int a = 0; a < count; ++a) {
    const double div_r = position_divergence[a];
    const bool on = div_r < threshold || (flags[a] != interior_particle && div_r < leave);
    flags[a] = on ? open_surface : interior_particle;
    surface += on;
  }
  return surface;
}

}  // namespace fibresph
