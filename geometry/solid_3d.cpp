#include "geometry/solid_3d.hpp"

#include <filesystem>
#include <stdexcept>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

namespace fibresph::geometry {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, CGAL::AABB_face_graph_triangle_primitive<Mesh>>>;
using Inside = CGAL::Side_of_triangle_mesh<Mesh, Kernel>;
namespace PMP = CGAL::Polygon_mesh_processing;

Vec<3> vec(const Point& p) { return Vec<3>(p.x(), p.y(), p.z()); }
Point point(const Vec<3>& x) { return Point(x[0], x[1], x[2]); }

// A solid needs a closed surface that does not cross itself and encloses a volume; it is then
// oriented outward.
void check_solid(Mesh& mesh, const std::string& what) {
  if (mesh.number_of_faces() == 0) throw std::invalid_argument(what + " has no faces");
  if (!CGAL::is_triangle_mesh(mesh) && !PMP::triangulate_faces(mesh))
    throw std::invalid_argument(what + ": its faces could not be triangulated");
  if (!CGAL::is_closed(mesh))
    throw std::invalid_argument(what + " is not closed (it has boundary edges), so it does not bound a solid");
  if (PMP::does_self_intersect(mesh)) throw std::invalid_argument(what + " intersects itself");
  if (!PMP::is_outward_oriented(mesh)) PMP::reverse_face_orientations(mesh);
  if (!(PMP::volume(mesh) > 0.0)) throw std::invalid_argument(what + " encloses no volume");
}

}  // namespace

struct Solid3D::Impl {
  Mesh mesh;
  // Built on the first query, dropped when the mesh changes.
  mutable std::unique_ptr<Tree> tree;
  mutable std::unique_ptr<Inside> inside;

  const Tree& query_tree() const {
    if (!tree) {
      tree = std::make_unique<Tree>(faces(mesh).first, faces(mesh).second, mesh);
      tree->accelerate_distance_queries();
      inside = std::make_unique<Inside>(mesh);
    }
    return *tree;
  }
  void changed() {
    inside.reset();
    tree.reset();
  }
  SurfacePoint surface_point(const Vec<3>& x, const Tree::Point_and_primitive_id& nearest) const {
    const auto n = PMP::compute_face_normal(nearest.second, mesh);
    return {vec(nearest.first), Vec<3>(n.x(), n.y(), n.z()), (vec(nearest.first) - x).norm(), std::size_t(nearest.second)};
  }
};

Solid3D::Solid3D() : impl_(std::make_unique<Impl>()) {}
Solid3D::~Solid3D() = default;
Solid3D::Solid3D(Solid3D&&) noexcept = default;
Solid3D& Solid3D::operator=(Solid3D&&) noexcept = default;

Solid3D Solid3D::read(const std::string& path, double scale, const Vec<3>& translate) {
  const std::string what = "mesh '" + path + "'";
  if (!std::filesystem::is_regular_file(path))
    throw std::invalid_argument(what + ": " + (std::filesystem::exists(path) ? "not a regular file" : "no such file"));
  Solid3D solid;
  Mesh& mesh = solid.impl_->mesh;
  // Reads a polygon soup, merges duplicate points (STL stores each triangle's corners) and
  // orients it before building the surface.
  if (!PMP::IO::read_polygon_mesh(path, mesh) || mesh.number_of_faces() == 0)
    throw std::invalid_argument(what + ": cannot be read as a polygon mesh (STL, OFF, OBJ or PLY), or it is not a manifold surface");
  for (auto v : mesh.vertices()) mesh.point(v) = point(scale * vec(mesh.point(v)) + translate);
  check_solid(mesh, what);
  return solid;
}

Solid3D Solid3D::from_mesh(const TriangleMesh& input) {
  Solid3D solid;
  std::vector<Point> points;
  for (const auto& v : input.vertices) points.push_back(point(v));
  std::vector<std::array<std::size_t, 3>> polygons;
  for (const auto& t : input.triangles) polygons.push_back({std::size_t(t[0]), std::size_t(t[1]), std::size_t(t[2])});
  if (!PMP::is_polygon_soup_a_polygon_mesh(polygons))
    throw std::invalid_argument("the triangles do not form a manifold, consistently oriented surface");
  PMP::polygon_soup_to_polygon_mesh(points, polygons, solid.impl_->mesh);
  check_solid(solid.impl_->mesh, "the mesh");
  return solid;
}

void Solid3D::unite(const Solid3D& other) {
  if (other.empty()) return;
  if (empty()) {
    impl_->mesh = other.impl_->mesh;
    impl_->changed();
    return;
  }
  // Corefinement refines both inputs along their intersection: work on copies.
  Mesh a = impl_->mesh, b = other.impl_->mesh, united;
  if (!PMP::corefine_and_compute_union(a, b, united))
    throw std::invalid_argument("the union of the meshes is not a closed manifold surface (do two of them touch along an edge or at a point only?)");
  impl_->mesh = std::move(united);
  impl_->changed();
}

bool Solid3D::empty() const { return impl_->mesh.number_of_faces() == 0; }
double Solid3D::volume() const { return empty() ? 0.0 : PMP::volume(impl_->mesh); }
double Solid3D::area() const { return empty() ? 0.0 : PMP::area(impl_->mesh); }
std::size_t Solid3D::triangle_count() const { return impl_->mesh.number_of_faces(); }

std::pair<Vec<3>, Vec<3>> Solid3D::bounding_box() const {
  const auto box = PMP::bbox(impl_->mesh);
  return {Vec<3>(box.xmin(), box.ymin(), box.zmin()), Vec<3>(box.xmax(), box.ymax(), box.zmax())};
}

bool Solid3D::contains(const Vec<3>& x) const {
  if (empty()) return false;
  impl_->query_tree();
  return (*impl_->inside)(point(x)) != CGAL::ON_UNBOUNDED_SIDE;
}

SurfacePoint Solid3D::closest(const Vec<3>& x) const {
  if (empty()) throw std::logic_error("Solid3D::closest on an empty solid");
  return impl_->surface_point(x, impl_->query_tree().closest_point_and_primitive(point(x)));
}

SurfacePoint Solid3D::closest(const Vec<3>& x, const SurfacePoint& near) const {
  if (empty()) throw std::logic_error("Solid3D::closest on an empty solid");
  const Tree::Point_and_primitive_id hint(point(near.point), Mesh::Face_index(static_cast<Mesh::size_type>(near.face)));
  return impl_->surface_point(x, impl_->query_tree().closest_point_and_primitive(point(x), hint));
}

}  // namespace fibresph::geometry
