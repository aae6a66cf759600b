#include "geometry/shapes.hpp"

namespace fibresph::geometry {

const char* face_name(int face) {
  static const char* names[] = {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"};
  return face >= 0 && face < 6 ? names[face] : "?";
}

}  // namespace fibresph::geometry
