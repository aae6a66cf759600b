#pragma once
// The wetted surfaces of a casting's moulds as post-processing measures them: the sides and floor
// of each open-topped mould, the cut-outs and the user's polygon walls inside it. 2D, or the x-z
// cross-section of a 3D casting (a slice along y, io/scene). Distances are exact (segments and
// circles), so statistics against wall distance need no particle-based estimate.
#include <vector>

#include <Eigen/Core>

#include "geometry/shapes.hpp"

namespace fibresph::postproc {

class MouldWalls {
 public:
  MouldWalls(const geometry::Casting2D& casting, int dimension);

  bool empty() const { return cavities_.empty(); }
  int dimension() const { return dimension_; }
  // Inside a mould's cavity and outside every cut-out and polygon in it.
  bool in_cavity(const Eigen::Vector3d& x) const;

  struct Nearest {
    double distance = 0.0;
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // unit, from the surface towards x
  };
  // The nearest wetted surface of the mould whose cavity holds x (meaningful inside a cavity).
  Nearest nearest(const Eigen::Vector3d& x) const;

  // Bounding box of all cavities (3D: y from the scene's slice, given by the caller).
  Eigen::Vector3d lower() const { return lower_; }
  Eigen::Vector3d upper() const { return upper_; }

 private:
  Eigen::Vector2d plane(const Eigen::Vector3d& x) const { return {x[0], x[dimension_ - 1]}; }
  Eigen::Vector3d lift(const Eigen::Vector2d& v) const {
    Eigen::Vector3d r = Eigen::Vector3d::Zero();
    r[0] = v[0];
    r[dimension_ - 1] = v[1];
    return r;
  }
  struct Segment { Eigen::Vector2d a, b; };
  struct Circle { Eigen::Vector2d centre; double radius; };
  struct Cavity {
    Eigen::Vector2d lower, upper;
    std::vector<Segment> segments;  // sides and floor (the top is open), polygon edges
    std::vector<Circle> circles;
    std::vector<std::vector<Eigen::Vector2d>> polygons;
  };
  int cavity_of(const Eigen::Vector2d& p) const;
  int dimension_;
  std::vector<Cavity> cavities_;
  Eigen::Vector3d lower_ = Eigen::Vector3d::Zero(), upper_ = Eigen::Vector3d::Zero();
};

}  // namespace fibresph::postproc
