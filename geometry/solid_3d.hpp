#pragma once
// A 3D solid of the user's own shape: closed triangle meshes (STL, OFF, OBJ or PLY files) united
// with CGAL's Polygon Mesh Processing corefinement, queried through an AABB tree (closest surface
// point, so depth and wall normal) and a ray-shooting inside test. Only solid_3d.cpp includes
// CGAL: a translation unit with corefinement and AABB trees takes three minutes to compile.
#include <cstddef>
#include <memory>
#include <string>
#include <utility>

#include "geometry/triangle_mesh.hpp"

namespace fibresph::geometry {

struct SurfacePoint {
  Vec<3> point;        // nearest point of the surface
  Vec<3> face_normal;  // outward unit normal of the triangle it lies on
  double distance = 0.0;
  std::size_t face = 0;  // that triangle, for a query nearby to start from (closest(x, near))
};

class Solid3D {
 public:
  Solid3D();
  ~Solid3D();
  Solid3D(Solid3D&&) noexcept;
  Solid3D& operator=(Solid3D&&) noexcept;

  // Reads a mesh file, scales it about the origin, then translates it. Throws
  // std::invalid_argument, naming the file, when it cannot be read or does not bound a solid
  // (not closed, self-intersecting, no volume). Faces are triangulated and the orientation is
  // made outward.
  static Solid3D read(const std::string& path, double scale = 1.0, const Vec<3>& translate = Vec<3>::Zero());
  // The same checks on a mesh given in code.
  static Solid3D from_mesh(const TriangleMesh& mesh);

  // this := this united with other (corefinement). Throws std::invalid_argument when the union
  // is not a closed manifold surface (two solids touching along an edge only).
  void unite(const Solid3D& other);

  bool empty() const;
  double volume() const;
  double area() const;
  std::size_t triangle_count() const;
  std::pair<Vec<3>, Vec<3>> bounding_box() const;
  bool contains(const Vec<3>& x) const;  // inside or on the surface
  SurfacePoint closest(const Vec<3>& x) const;
  // The same, starting from a surface point that this solid's closest() returned for a query near
  // x: the search for a first candidate is skipped and the tree is pruned from its distance
  // (points of a lattice queried in order). Where two triangles are equally near (a point on the
  // bisector of an edge), either may be the one reported, so the result can depend on the hint.
  SurfacePoint closest(const Vec<3>& x, const SurfacePoint& near) const;
  double distance(const Vec<3>& x) const { return closest(x).distance; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fibresph::geometry
