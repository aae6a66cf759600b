#pragma once
// Leak checks for 3D walls of the user's own shape (scene key meshes): how deep the mix has
// gone into the meshes' solid, how many mix particles went through it (deeper than r0 / 2) or out
// of the domain, and how many fibres cut through it. The same numbers as CastingMetrics gives for
// moulds and hoppers, from the solid the walls were seeded on.
#include <cstdint>
#include <string>
#include <vector>

#include "geometry/shapes.hpp"
#include "geometry/solid_3d.hpp"
#include "sim/particles.hpp"

namespace fibresph::postproc {

struct WallLeakSample {
  double wall_penetration = 0.0;  // deepest a mix particle is inside the solid [m]
  int leaked = 0;                 // mix particles deeper than r0 / 2 inside it, or outside the domain
  int fibres_crossing_walls = 0;  // fibres with a point deeper than r0 / 2 inside it
};

class MeshWallMetrics {
 public:
  MeshWallMetrics(const std::vector<geometry::MeshWall>& meshes, double r0, const Vec<3>& domain_min, const Vec<3>& domain_max);
  bool active() const { return !solid_.empty(); }
  WallLeakSample sample(const ParticleSet<3>& particles) const;

 private:
  // Depth of x inside the solid (0 outside it).
  double depth(const Vec<3>& x) const;
  geometry::Solid3D solid_;
  double r0_ = 0.0;
  Vec<3> domain_min_, domain_max_;
  // Cells of r0 over the domain, classified once: 0 clear of the solid, 1 inside it farther than
  // r0 from its surface, 2 near the surface (only there a particle needs the exact test).
  std::vector<std::uint8_t> cell_state_;
  std::array<int, 3> cells_{};
};

}  // namespace fibresph::postproc
