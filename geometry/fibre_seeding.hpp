#pragma once
// Random fibres in the mix (issue 4): each fibre takes two mix particles as its ends, placed exactly
// one fibre length apart along a random direction (uniform in angle in 2D, on the sphere in 3D).
// Replacing two particles keeps the particle volume. The fibre's mass (steel density, length,
// diameter) is shared equally between its ends: each end is its parcel of mix, r0^D, with half the
// fibre in place of the mix it displaces, m = rho_mix (r0^D - V_f / 2) + rho_s V_f / 2. (An end
// of steel mass alone would be a parcel four times lighter than the mix at r0 = 10 mm in 2D, a
// bubble that the projection accelerates four times harder: the coarse casting blew up with it.) A fibre must lie wholly in the mix: every point
// of it within r0 of a mix particle, so it crosses no wall and no gap. The same seed gives the
// same fibres.
#include <cstdint>

#include "sim/particles.hpp"

namespace fibresph::geometry {

struct FibreSeeding {
  int count = 0;                 // fibres wanted; 0 = from volume_fraction
  double volume_fraction = 0.0;  // of the mix volume (area in 2D) occupied by steel
  double length = 0.03;          // L0 [m]
  double diameter = 5e-4;        // [m]
  double density = 7850.0;       // steel [kg/m^3]
  std::uint64_t seed = 1;

  bool wanted() const { return count > 0 || volume_fraction > 0.0; }
};

// Number of fibres for a volume fraction of the mix: 2D counts a fibre as the strip L d per unit
// depth, 3D as the cylinder pi d^2 L / 4.
template <int D>
int fibre_count_for(const FibreSeeding& fibres, double mix_volume);

// Volume of one fibre, V_f: pi d^2 L / 4 in 3D, the strip L d per unit depth in 2D.
template <int D>
double fibre_volume(const FibreSeeding& fibres);

// Mass of one fibre end in a parcel of volume r0^D of a mix of density mix_density.
template <int D>
double fibre_end_mass(const FibreSeeding& fibres, double mix_density, double r0);

// Turns pairs of the particles' mix particles into fibres (kind fibre, fibre mass, density set so
// that each keeps its particle volume r0^D). Throws std::invalid_argument, naming the fibres.*
// key, if the mix cannot hold them.
template <int D>
void seed_fibres(ParticleSet<D>& particles, const FibreSeeding& fibres, double r0, double mix_density);

}  // namespace fibresph::geometry
