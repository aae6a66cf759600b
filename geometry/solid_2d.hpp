#pragma once
// The solid walls of a 2D scene as a region of the plane, built from polygons by Boolean union and
// difference with CGAL (exact constructions) and handed on as plain boundary loops. Only
// solid_2d.cpp includes CGAL: its headers cost about 25 s per translation unit.
#include <memory>
#include <vector>

#include "sim/vec.hpp"

namespace fibresph::geometry {

// A closed boundary curve of the solid, as a polygon whose last vertex connects to the first.
// Oriented with the solid on the left: counter-clockwise around a solid piece, clockwise around
// a hole in it.
struct BoundaryLoop {
  std::vector<Vec<2>> vertices;
};

class Solid2D {
 public:
  Solid2D();
  ~Solid2D();
  Solid2D(Solid2D&&) noexcept;
  Solid2D& operator=(Solid2D&&) noexcept;

  // A simple polygon (either orientation). Throws std::invalid_argument when it is not simple
  // (self-intersecting) or has fewer than three distinct vertices.
  void add(const std::vector<Vec<2>>& polygon);
  void subtract(const std::vector<Vec<2>>& polygon);

  double area() const;
  bool contains(const Vec<2>& x) const;  // inside or on the boundary
  bool empty() const;
  std::vector<BoundaryLoop> boundary() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// A circle as a polygon whose edges are at most `max_edge` long (vertices on the circle).
std::vector<Vec<2>> circle_polygon(const Vec<2>& centre, double radius, double max_edge);
std::vector<Vec<2>> rectangle_polygon(const Vec<2>& lower, const Vec<2>& upper);

}  // namespace fibresph::geometry
