#include "geometry/solid_2d.hpp"

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_set_2.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <stdexcept>
#include <string>

namespace fibresph::geometry {

namespace {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Point = Kernel::Point_2;
using Polygon = CGAL::Polygon_2<Kernel>;
using PolygonWithHoles = CGAL::Polygon_with_holes_2<Kernel>;
using PolygonSet = CGAL::Polygon_set_2<Kernel>;

Polygon to_cgal(const std::vector<Vec<2>>& vertices) {
  Polygon polygon;
  for (const auto& v : vertices) {
    const Point p(v[0], v[1]);
    if (polygon.is_empty() || p != *(polygon.vertices_end() - 1)) polygon.push_back(p);
  }
  if (polygon.size() > 1 && polygon[0] == *(polygon.vertices_end() - 1)) polygon.erase(polygon.vertices_end() - 1);
  if (polygon.size() < 3) throw std::invalid_argument("a polygon needs at least three distinct vertices");
  if (!polygon.is_simple()) throw std::invalid_argument("the polygon intersects itself");
  if (polygon.orientation() == CGAL::CLOCKWISE) polygon.reverse_orientation();
  return polygon;
}

BoundaryLoop to_loop(const Polygon& polygon, bool solid_inside) {
  BoundaryLoop loop;
  for (auto v = polygon.vertices_begin(); v != polygon.vertices_end(); ++v)
    loop.vertices.push_back(Vec<2>(CGAL::to_double(v->x()), CGAL::to_double(v->y())));
  // Solid on the left: counter-clockwise for an outer boundary, clockwise for a hole.
  const bool ccw = polygon.orientation() == CGAL::COUNTERCLOCKWISE;
  if (ccw != solid_inside) std::reverse(loop.vertices.begin(), loop.vertices.end());
  return loop;
}

}  // namespace

struct Solid2D::Impl {
  PolygonSet set;
};

Solid2D::Solid2D() : impl_(std::make_unique<Impl>()) {}
Solid2D::~Solid2D() = default;
Solid2D::Solid2D(Solid2D&&) noexcept = default;
Solid2D& Solid2D::operator=(Solid2D&&) noexcept = default;

void Solid2D::add(const std::vector<Vec<2>>& polygon) { impl_->set.join(to_cgal(polygon)); }
void Solid2D::subtract(const std::vector<Vec<2>>& polygon) { impl_->set.difference(to_cgal(polygon)); }

bool Solid2D::empty() const { return impl_->set.is_empty(); }

bool Solid2D::contains(const Vec<2>& x) const {
  return impl_->set.oriented_side(Point(x[0], x[1])) != CGAL::ON_NEGATIVE_SIDE;
}

double Solid2D::area() const {
  std::vector<PolygonWithHoles> pieces;
  impl_->set.polygons_with_holes(std::back_inserter(pieces));
  Kernel::FT total = 0;
  for (const auto& piece : pieces) {
    total += CGAL::abs(piece.outer_boundary().area());
    for (auto h = piece.holes_begin(); h != piece.holes_end(); ++h) total -= CGAL::abs(h->area());
  }
  return CGAL::to_double(total);
}

std::vector<BoundaryLoop> Solid2D::boundary() const {
  std::vector<PolygonWithHoles> pieces;
  impl_->set.polygons_with_holes(std::back_inserter(pieces));
  std::vector<BoundaryLoop> loops;
  for (const auto& piece : pieces) {
    loops.push_back(to_loop(piece.outer_boundary(), true));
    for (auto h = piece.holes_begin(); h != piece.holes_end(); ++h) loops.push_back(to_loop(*h, false));
  }
  return loops;
}

std::vector<Vec<2>> circle_polygon(const Vec<2>& centre, double radius, double max_edge) {
  const double pi = std::acos(-1.0);
  const int n = std::max(16, static_cast<int>(std::ceil(2.0 * pi * radius / max_edge)));
  std::vector<Vec<2>> vertices;
  for (int i = 0; i < n; ++i) {
    const double angle = 2.0 * pi * i / n;
    vertices.push_back(centre + radius * Vec<2>(std::cos(angle), std::sin(angle)));
  }
  return vertices;
}

std::vector<Vec<2>> rectangle_polygon(const Vec<2>& lower, const Vec<2>& upper) {
  return {lower, Vec<2>(upper[0], lower[1]), upper, Vec<2>(lower[0], upper[1])};
}

}  // namespace fibresph::geometry
