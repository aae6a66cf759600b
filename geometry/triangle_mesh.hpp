#pragma once
// A triangle surface as plain vertex and triangle lists, for the 3D solids of the user's own
// shape (geometry/solid_3d) and for building simple closed meshes in code: boxes and cylinders,
// written as OFF files a scene can name (tests and examples).
#include <array>
#include <string>
#include <vector>

#include "sim/vec.hpp"

namespace fibresph::geometry {

struct TriangleMesh {
  std::vector<Vec<3>> vertices;
  std::vector<std::array<int, 3>> triangles;  // counter-clockwise seen from outside
};

// The closed surface of the box [lower, upper], outward oriented.
TriangleMesh box_mesh(const Vec<3>& lower, const Vec<3>& upper);

// A closed cylinder of `segments` sides (vertices on the circle) around the axis from `base` to
// `base + length * axis`, outward oriented.
TriangleMesh cylinder_mesh(const Vec<3>& base, const Vec<3>& axis, double radius, double length, int segments);

// Writes the mesh as OFF (atomically); throws std::runtime_error when it cannot.
void write_off(const TriangleMesh& mesh, const std::string& path);

}  // namespace fibresph::geometry
