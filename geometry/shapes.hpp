#pragma once
// Shapes a scene names, as plain structs: axis-aligned boxes, the casting scenes' moulds, hoppers,
// cut-outs and polygons, and (3D) solids bounded by triangle meshes.
#include <array>
#include <string>
#include <vector>

#include "sim/vec.hpp"

namespace fibresph::geometry {

// A container wall: the box [lower, upper] is the space the fluid may occupy; boundary particles
// fill layers outside each closed face. Faces are indexed 2k (lower side of axis k) and 2k+1 (upper).
template <int D>
struct BoxWall {
  std::string name;
  Vec<D> lower, upper;
  std::array<bool, 2 * D> closed{};
};

// A block of fluid seeded on a lattice of spacing r0 (cell centres).
template <int D>
struct FluidBlock {
  Vec<D> lower, upper;
  Vec<D> velocity = Vec<D>::Zero();
};

// The casting scenes of the paper (2D, section 3): a hopper discharging through a bottom outlet
// into an open-topped mould, optionally with circular cut-outs and walls of the user's own shape.
// Each becomes a solid of thickness wall_thickness (geometry/casting_2d).

// An open-topped mould whose cavity is [lower, lower + size].
struct Mould2D {
  std::string name = "mould";
  Vec<2> lower = Vec<2>::Zero();
  Vec<2> size = Vec<2>(0.2, 0.2);
};

// A hopper with straight (sloping or vertical) sides: an outlet of outlet_width at height outlet_y,
// widening to top_width at outlet_y + height, centred on centre_x. It holds the mix up to
// fill_height above the outlet. A gate closes the outlet until gate_open_time (none when 0).
struct Hopper2D {
  std::string name = "hopper";
  double centre_x = 0.0, outlet_y = 0.0;
  double outlet_width = 0.05, top_width = 0.2, height = 0.2;
  double fill_height = 0.0;
  double gate_open_time = 0.0;
};

// A solid disk (in the paper a 90 mm duct former at the centre of the mould).
struct CutOut2D {
  std::string name = "cutout";
  Vec<2> centre = Vec<2>::Zero();
  double radius = 0.045;
};

// A solid of the user's own shape: a simple polygon.
struct PolygonWall2D {
  std::string name = "polygon";
  std::vector<Vec<2>> vertices;
};

// 3D only: a solid of the user's own shape, bounded by a closed triangle mesh (STL, OFF, OBJ or
// PLY), scaled about the origin and then translated (geometry/solid_3d).
struct MeshWall {
  std::string name = "mesh";
  std::string file;
  double scale = 1.0;
  Vec<3> translate = Vec<3>::Zero();
};

struct Casting2D {
  std::vector<Mould2D> moulds;
  std::vector<Hopper2D> hoppers;
  std::vector<CutOut2D> cutouts;
  std::vector<PolygonWall2D> polygons;
  bool empty() const { return moulds.empty() && hoppers.empty() && cutouts.empty() && polygons.empty(); }
};

const char* face_name(int face);  // "xmin", "xmax", "ymin", ...

}  // namespace fibresph::geometry
