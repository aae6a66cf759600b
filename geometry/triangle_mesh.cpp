#include "geometry/triangle_mesh.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include <Eigen/Geometry>

namespace fibresph::geometry {

TriangleMesh box_mesh(const Vec<3>& lo, const Vec<3>& hi) {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i) m.vertices.emplace_back(i & 1 ? hi[0] : lo[0], i & 2 ? hi[1] : lo[1], i & 4 ? hi[2] : lo[2]);
  // Two triangles per face, each listed counter-clockwise seen from outside.
  const int quads[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  for (const auto& q : quads) {
    m.triangles.push_back({q[0], q[1], q[2]});
    m.triangles.push_back({q[0], q[2], q[3]});
  }
  return m;
}

TriangleMesh cylinder_mesh(const Vec<3>& base, const Vec<3>& axis_in, double radius, double length, int segments) {
  const Vec<3> axis = axis_in.normalized();
  // Two directions across the axis, (e1, e2, axis) right-handed.
  const Vec<3> helper = std::abs(axis[0]) < 0.9 ? Vec<3>(1, 0, 0) : Vec<3>(0, 1, 0);
  const Vec<3> e1 = axis.cross(helper).normalized(), e2 = axis.cross(e1);
  TriangleMesh m;
  const double pi = 3.14159265358979323846;
  for (int end = 0; end < 2; ++end)
    for (int i = 0; i < segments; ++i) {
      const double angle = 2.0 * pi * i / segments;
      m.vertices.push_back(base + end * length * axis + radius * (std::cos(angle) * e1 + std::sin(angle) * e2));
    }
  const int bottom = static_cast<int>(m.vertices.size());
  m.vertices.push_back(base);
  m.vertices.push_back(base + length * axis);
  const int top = bottom + 1;
  for (int i = 0; i < segments; ++i) {
    const int j = (i + 1) % segments;
    m.triangles.push_back({i, j, segments + j});
    m.triangles.push_back({i, segments + j, segments + i});
    m.triangles.push_back({bottom, j, i});
    m.triangles.push_back({top, segments + i, segments + j});
  }
  return m;
}

void write_off(const TriangleMesh& mesh, const std::string& path) {
  std::ostringstream out;
  out << std::setprecision(17) << "OFF\n" << mesh.vertices.size() << ' ' << mesh.triangles.size() << " 0\n";
  for (const auto& v : mesh.vertices) out << v[0] << ' ' << v[1] << ' ' << v[2] << '\n';
  for (const auto& t : mesh.triangles) out << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  // Under a temporary name first, so that a reader never sees half a mesh.
  const std::string temporary = path + ".tmp";
  {
    std::ofstream file(temporary, std::ios::binary);
    if (!(file << out.str()) || !file.flush()) throw std::runtime_error("cannot write mesh '" + path + "'");
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    std::remove(temporary.c_str());
    throw std::runtime_error("cannot write mesh '" + path + "'");
  }
}

}  // namespace fibresph::geometry
