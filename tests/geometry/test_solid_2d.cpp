// 2D solids from CGAL Boolean operations and the wall layers seeded on them: areas against the
// analytic values, particle counts against perimeter / r0, normals, spacing and corner coverage.
#include <gtest/gtest.h>

#include <cmath>

#include "geometry/solid_2d.hpp"
#include "geometry/wall_layers_2d.hpp"

namespace fibresph::geometry {
namespace {

const double pi = std::acos(-1.0);
constexpr double W = 0.2, r0 = 0.005, R = 0.045;  // the paper's mould and 90 mm cut-out
constexpr int layers = 3;

// The mould of the paper: an open-topped frame around [0, W]^2, walls 2 * layers * r0 thick.
Solid2D mould_with_cut_out() {
  const double t = 2 * layers * r0;
  Solid2D solid;
  solid.add(rectangle_polygon(Vec<2>(-t, -t), Vec<2>(W + t, W)));
  solid.subtract(rectangle_polygon(Vec<2>(0, 0), Vec<2>(W, W + 1)));
  solid.add(circle_polygon(Vec<2>(W / 2, W / 2), R, r0 / 8));
  return solid;
}

TEST(Solid2D, CavityAreaOfAMouldWithACutOut) {
  Solid2D cavity;
  cavity.add(rectangle_polygon(Vec<2>(0, 0), Vec<2>(W, W)));
  cavity.subtract(circle_polygon(Vec<2>(W / 2, W / 2), R, r0 / 8));
  const double exact = W * W - pi * R * R;
  EXPECT_NEAR(cavity.area() / exact, 1.0, 0.005);
  EXPECT_TRUE(cavity.contains(Vec<2>(0.01, 0.01)));
  EXPECT_FALSE(cavity.contains(Vec<2>(W / 2, W / 2)));
  EXPECT_EQ(cavity.boundary().size(), 2u);  // the square and the hole
}

TEST(Solid2D, RefusesASelfIntersectingPolygon) {
  Solid2D solid;
  EXPECT_THROW(solid.add({Vec<2>(0, 0), Vec<2>(1, 1), Vec<2>(1, 0), Vec<2>(0, 1)}), std::invalid_argument);
}

TEST(WallLayers2D, CutOutRingsFollowTheCircle) {
  Solid2D disk;
  disk.add(circle_polygon(Vec<2>(0, 0), R, r0 / 8));
  const auto seeds = seed_wall_layers(disk.boundary(), r0, layers);
  for (int j = 0; j < layers; ++j) {
    const double radius = R - (j + 0.5) * r0;
    int count = 0;
    for (const auto& s : seeds)
      if (std::abs(s.depth - (j + 0.5) * r0) < 0.05 * r0) {
        ++count;
        EXPECT_NEAR(s.position.norm(), radius, 0.01 * r0);
        EXPECT_GT(s.normal.dot(s.position.normalized()), 0.999);
      }
    EXPECT_NEAR(count, 2 * pi * radius / r0, 1.0) << "layer " << j;
  }
  EXPECT_EQ(static_cast<int>(seeds.size()), [&] {
    int n = 0;
    for (int j = 0; j < layers; ++j) n += static_cast<int>(std::lround(2 * pi * (R - (j + 0.5) * r0) / r0));
    return n;
  }());
}

TEST(WallLayers2D, MouldIsCoveredWithoutGapsOrDoubles) {
  const Solid2D solid = mould_with_cut_out();
  const auto loops = solid.boundary();
  const auto seeds = seed_wall_layers(loops, r0, layers);
  double closest_pair = 1e9;
  for (std::size_t a = 0; a < seeds.size(); ++a)
    for (std::size_t b = a + 1; b < seeds.size(); ++b)
      closest_pair = std::min(closest_pair, (seeds[a].position - seeds[b].position).norm());
  EXPECT_GE(closest_pair, 0.6 * r0) << "doubled particles";
  // Every point of the solid within the kernel support of the surface (3 r0) has a particle
  // within 0.9 r0 (a lattice leaves at most 0.71 r0, a missing particle 1 r0 or more): no gaps
  // at the inside corners, the rim or around the cut-out.
  int gaps = 0;
  for (double x = -0.03; x <= W + 0.03; x += r0 / 4)
    for (double y = -0.03; y <= W; y += r0 / 4) {
      const Vec<2> p(x, y);
      if (!solid.contains(p) || distance_to_boundary(loops, p) > layers * r0 - 0.5 * r0) continue;
      double nearest = 1e9;
      for (const auto& s : seeds) nearest = std::min(nearest, (s.position - p).norm());
      if (nearest > 0.9 * r0) {
        ++gaps;
        ADD_FAILURE() << "gap at (" << x << ", " << y << "): nearest particle " << nearest / r0 << " r0";
      }
    }
  EXPECT_EQ(gaps, 0);
  // Wall-layer particles along the inner faces: perimeter / r0 within a few per cent.
  int first_layer = 0;
  for (const auto& s : seeds) {
    const Vec<2> surface = s.position + s.depth * s.normal;  // nearest point of the surface
    const bool inner_face = (std::abs(surface[0]) < 1e-9 || std::abs(surface[0] - W) < 1e-9 || std::abs(surface[1]) < 1e-9) &&
                            surface[0] > -1e-9 && surface[0] < W + 1e-9 && surface[1] > -1e-9 && surface[1] < W - 1e-9;
    first_layer += s.depth < r0 && inner_face;
  }
  const double inner_faces = (W + 2 * W) / r0;
  EXPECT_NEAR(first_layer / inner_faces, 1.0, 0.05);
  for (const auto& s : seeds) {
    EXPECT_NEAR(s.normal.norm(), 1.0, 1e-9);
    EXPECT_TRUE(solid.contains(s.position));
  }
}

}  // namespace
}  // namespace fibresph::geometry
