#pragma once
// Shapes a scene names, as plain structs. Axis-aligned boxes for now; the CGAL-built moulds and
// hoppers (issue 3) will sit beside them behind the same seeding interface.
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

const char* face_name(int face);  // "xmin", "xmax", "ymin", ...

}  // namespace fibresph::geometry
