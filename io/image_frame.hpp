#pragma once
// What io/ writes about a field on a regular grid (vtkImageData, .vti): cells of one size from an
// origin, named cell arrays, and cells to hide (no data there: ParaView leaves them out instead of
// drawing values that look like data).
#include <array>
#include <vector>

#include "io/particle_frame.hpp"

namespace fibresph::io {

struct ImageFrame {
  double time = 0.0;
  std::array<double, 3> origin{0.0, 0.0, 0.0};
  double spacing = 1.0;
  std::array<int, 3> cells{1, 1, 1};  // cells[2] = 1 with a 2D grid (one layer of points in z)
  int dimension = 2;
  std::vector<PointArray> cell_arrays;  // one value (tuple) per cell, x fastest
  std::vector<unsigned char> hidden;    // 1 = hidden cell; empty = none

  int cell_count() const { return cells[0] * cells[1] * cells[2]; }
  const PointArray* find(const std::string& name) const;
};

}  // namespace fibresph::io
