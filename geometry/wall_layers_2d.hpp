#pragma once
// Boundary particles of a 2D solid given by its boundary loops (geometry/solid_2d): layer j lies
// on the curve of points at depth (j + 1/2) r0 inside the solid, sampled at a spacing as close to
// r0 as a whole number of intervals allows, so curved walls (a circular cut-out) are followed
// rather than staircased. Around a reflex corner of the solid (the inside corner of a mould) that
// curve is an arc, which fills the corner; at a convex corner (an outlet lip) the offsets of the
// two faces meet at the bisector. Each particle carries its outward wall normal (towards the fluid)
// and its depth behind the surface.
#include <vector>

#include "geometry/solid_2d.hpp"

namespace fibresph::geometry {

struct WallSeed {
  Vec<2> position;
  Vec<2> normal;  // unit, from the solid towards the fluid
  double depth;   // distance to the solid's surface
};

// Distance from x to the nearest boundary edge, and the nearest boundary point.
double distance_to_boundary(const std::vector<BoundaryLoop>& loops, const Vec<2>& x, Vec<2>* closest = nullptr);

std::vector<WallSeed> seed_wall_layers(const std::vector<BoundaryLoop>& loops, double r0, int layers);

}  // namespace fibresph::geometry
