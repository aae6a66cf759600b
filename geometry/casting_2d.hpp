#pragma once
// The 2D casting scene (mould, hopper, gate, cut-outs, polygons) as particles: one CGAL solid for
// all walls (geometry/solid_2d), wall and dummy layers that follow its surface
// (geometry/wall_layers_2d), and the mix on the lattice inside the hopper.
#include <array>
#include <limits>
#include <string>
#include <vector>

#include "geometry/shapes.hpp"
#include "geometry/wall_layers_2d.hpp"
#include "geometry/input_error.hpp"

namespace fibresph::geometry {

struct CastingWall {
  std::string name;
  double removed_at = std::numeric_limits<double>::infinity();  // a gate opens (is removed) then
  InputPart made_by;  // the casting part that made it: {"hoppers", 0, ""}, {"hoppers", 0, "gate_open_time"}
};

struct CastingParticles2D {
  std::vector<CastingWall> walls;  // moulds, hoppers, cut-outs, polygons, then gates
  std::vector<WallSeed> boundary;  // ordered by wall, so a gate's particles come last
  std::vector<int> boundary_wall;  // index into walls
  std::vector<Vec<2>> fluid;       // the mix in the hoppers
  double mould_cavity_area = 0.0;  // of all moulds, cut-outs inside them removed [m^2]
  Solid2D solid;                     // all walls together
  std::vector<BoundaryLoop> surface; // its boundary
};

// The walls a casting becomes, in the order build_casting numbers them.
std::vector<CastingWall> casting_walls(const Casting2D& casting);

// Walls are 2 * layers * r0 thick, so that each dummy particle's nearest surface is the wetted one.
double casting_wall_thickness(double r0, int layers);

// The mix fills each hopper up to fill_height, or, when that is 0, to the height whose lattice
// holds the mould cavity area. Fluid lattice points are origin + (i + 1/2) r0 per axis. Throws
// std::invalid_argument (naming the shape) when a hopper cannot hold that much.
CastingParticles2D build_casting(const Casting2D& casting, double r0, int layers, const Vec<2>& origin);

// The inner corners of a hopper: outlet left/right, top left/right.
std::array<Vec<2>, 4> hopper_corners(const Hopper2D& hopper);

}  // namespace fibresph::geometry
