#pragma once
// Boundary particles of a 3D solid of the user's own shape (geometry/solid_3d): layer j lies on
// the surface of points at depth (j + 1/2) r0 inside the solid, with as many particles as its
// area / r0^2, spread evenly (no two nearer than about 0.7 r0), so that a curved or tilted wall is
// followed rather than staircased. Around an inside edge of the cavity (a reflex edge of the
// solid) that surface is a quarter cylinder, which fills the corner. Each particle carries its
// outward wall normal (towards the fluid) and its depth.
#include <vector>

#include "geometry/solid_3d.hpp"

namespace fibresph::geometry {

struct WallSeed3D {
  Vec<3> position;
  Vec<3> normal;  // unit, from the solid towards the fluid
  double depth;   // distance to the solid's surface
};

// Only lattice points in the box [lower, upper) are used (the domain).
std::vector<WallSeed3D> seed_wall_layers_3d(const Solid3D& solid, double r0, int layers, const Vec<3>& origin,
                                            const Vec<3>& lower, const Vec<3>& upper);

}  // namespace fibresph::geometry
