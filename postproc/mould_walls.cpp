#include "postproc/mould_walls.hpp"

#include <algorithm>
#include <limits>

namespace fibresph::postproc {

namespace {
bool inside_polygon(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p) {
  bool inside = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const auto& a = polygon[i];
    const auto& b = polygon[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      inside = !inside;
  }
  return inside;
}
}  // namespace

MouldWalls::MouldWalls(const geometry::Casting2D& casting, int dimension) : dimension_(dimension) {
  for (const auto& mould : casting.moulds) {
    Cavity c;
    c.lower = mould.lower;
    c.upper = mould.lower + mould.size;
    const Eigen::Vector2d a = c.lower, b(c.upper.x(), c.lower.y()), top_left(c.lower.x(), c.upper.y());
    c.segments = {{top_left, a}, {a, b}, {b, Eigen::Vector2d(c.upper)}};
    const auto within = [&](const Eigen::Vector2d& p) {
      return p.x() > c.lower.x() && p.x() < c.upper.x() && p.y() > c.lower.y() && p.y() < c.upper.y();
    };
    for (const auto& cut : casting.cutouts)
      if (within(cut.centre)) c.circles.push_back({cut.centre, cut.radius});
    for (const auto& polygon : casting.polygons) {
      std::vector<Eigen::Vector2d> vertices(polygon.vertices.begin(), polygon.vertices.end());
      if (std::none_of(vertices.begin(), vertices.end(), within)) continue;
      for (std::size_t i = 0; i < vertices.size(); ++i)
        c.segments.push_back({vertices[i], vertices[(i + 1) % vertices.size()]});
      c.polygons.push_back(std::move(vertices));
    }
    cavities_.push_back(std::move(c));
  }
  if (cavities_.empty()) return;
  Eigen::Vector2d lo = cavities_[0].lower, hi = cavities_[0].upper;
  for (const auto& c : cavities_) {
    lo = lo.cwiseMin(c.lower);
    hi = hi.cwiseMax(c.upper);
  }
  lower_ = lift(lo);
  upper_ = lift(hi);
}

int MouldWalls::cavity_of(const Eigen::Vector2d& p) const {
  for (std::size_t i = 0; i < cavities_.size(); ++i) {
    const auto& c = cavities_[i];
    if (p.x() >= c.lower.x() && p.x() <= c.upper.x() && p.y() >= c.lower.y() && p.y() <= c.upper.y())
      return static_cast<int>(i);
  }
  return -1;
}

bool MouldWalls::in_cavity(const Eigen::Vector3d& x) const {
  const Eigen::Vector2d p = plane(x);
  const int i = cavity_of(p);
  if (i < 0) return false;
  const auto& c = cavities_[i];
  for (const auto& circle : c.circles)
    if ((p - circle.centre).norm() < circle.radius) return false;
  for (const auto& polygon : c.polygons)
    if (inside_polygon(polygon, p)) return false;
  return true;
}

MouldWalls::Nearest MouldWalls::nearest(const Eigen::Vector3d& x) const {
  const Eigen::Vector2d p = plane(x);
  int i = cavity_of(p);
  if (i < 0) i = 0;  // outside every cavity: measured against the first mould
  const auto& c = cavities_[i];
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector2d normal = Eigen::Vector2d::UnitY();
  for (const auto& s : c.segments) {
    const Eigen::Vector2d e = s.b - s.a;
    const double t = std::clamp((p - s.a).dot(e) / e.squaredNorm(), 0.0, 1.0);
    const Eigen::Vector2d d = p - (s.a + t * e);
    if (d.norm() < best) {
      best = d.norm();
      // At a segment's end (a corner) the direction to it; on the segment its normal.
      normal = (t > 0.0 && t < 1.0) || d.norm() == 0.0 ? Eigen::Vector2d(-e.y(), e.x()).normalized() : d.normalized();
      if (normal.dot(d) < 0.0) normal = -normal;
    }
  }
  for (const auto& circle : c.circles) {
    const Eigen::Vector2d d = p - circle.centre;
    const double distance = std::abs(d.norm() - circle.radius);
    if (distance < best) {
      best = distance;
      normal = d.norm() >= circle.radius ? d.normalized() : Eigen::Vector2d(-d.normalized());
    }
  }
  return {best, lift(normal)};
}

}  // namespace fibresph::postproc
