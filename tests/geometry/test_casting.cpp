// The paper's casting geometry as particles: mix clear of every wall, enough of it to fill the
// mould, the cavity area with the cut-out, and the gate's particles last (so that it can open).
#include <gtest/gtest.h>

#include <cmath>

#include "geometry/casting_2d.hpp"
#include "postproc/casting_metrics.hpp"

namespace fibresph::geometry {
namespace {

constexpr double r0 = 0.005;
constexpr int layers = 3;

Casting2D paper_cut_out_scene(double gate_open_time = 0.0) {
  Casting2D c;
  c.moulds.push_back({"mould", Vec<2>(0, 0), Vec<2>(0.2, 0.2)});
  c.hoppers.push_back({"hopper", 0.1, 0.3, 0.06, 0.3, 0.25, 0.0, gate_open_time});
  c.cutouts.push_back({"cutout", Vec<2>(0.1, 0.1), 0.045});
  return c;
}

TEST(Casting2D, MixStartsClearOfEveryWallAndFillsTheMould) {
  const auto built = build_casting(paper_cut_out_scene(), r0, layers, Vec<2>(-0.15, -0.1));
  const double pi = std::acos(-1.0);
  EXPECT_NEAR(built.mould_cavity_area, 0.04 - pi * 0.045 * 0.045, 1e-12);
  EXPECT_GE(built.fluid.size() * r0 * r0, built.mould_cavity_area);
  EXPECT_LE(built.fluid.size() * r0 * r0, built.mould_cavity_area + 0.3 * r0);  // filled a row at a time
  for (const auto& x : built.fluid) {
    EXPECT_FALSE(built.solid.contains(x));
    EXPECT_GE(distance_to_boundary(built.surface, x), 0.5 * r0 * (1 - 1e-9));
  }
  for (const auto& b : built.boundary) {
    EXPECT_TRUE(built.solid.contains(b.position));
    EXPECT_NEAR(b.normal.norm(), 1.0, 1e-9);
  }
  // Every wall has particles, and they are grouped by wall.
  std::vector<int> count(built.walls.size(), 0);
  for (std::size_t k = 0; k < built.boundary_wall.size(); ++k) {
    ++count[built.boundary_wall[k]];
    if (k > 0) {
      EXPECT_GE(built.boundary_wall[k], built.boundary_wall[k - 1]);
    }
  }
  for (std::size_t w = 0; w < count.size(); ++w) EXPECT_GT(count[w], 0) << built.walls[w].name;
  // The cut-out's wall layer follows the circle: 2 pi (R - r0/2) / r0 particles.
  int cut_out_wall_layer = 0;
  for (std::size_t k = 0; k < built.boundary.size(); ++k)
    cut_out_wall_layer += built.boundary_wall[k] == 2 && built.boundary[k].depth < r0;
  EXPECT_NEAR(cut_out_wall_layer, 2 * pi * (0.045 - 0.5 * r0) / r0, 1.0);
}

TEST(Casting2D, GateComesLastAndClosesTheOutlet) {
  const auto built = build_casting(paper_cut_out_scene(0.5), r0, layers, Vec<2>(-0.15, -0.1));
  ASSERT_EQ(built.walls.size(), 4u);
  EXPECT_EQ(built.walls.back().name, "hopper_gate");
  EXPECT_EQ(built.walls.back().removed_at, 0.5);
  EXPECT_EQ(built.boundary_wall.back(), 3);
  // The outlet's centre line is covered by the gate's wall layer.
  bool covered = false;
  for (std::size_t k = 0; k < built.boundary.size(); ++k)
    covered = covered || (built.boundary_wall[k] == 3 && std::abs(built.boundary[k].position[0] - 0.1) < r0 &&
                          std::abs(built.boundary[k].position[1] - (0.3 - 0.5 * r0)) < 0.1 * r0);
  EXPECT_TRUE(covered);
}

TEST(Casting2D, RefusesAHopperThatCannotHoldTheMould) {
  Casting2D c = paper_cut_out_scene();
  c.hoppers[0].height = 0.05;
  EXPECT_THROW(build_casting(c, r0, layers, Vec<2>(-0.15, -0.1)), std::invalid_argument);
}

// The leak counter: a particle in the cavity, one a little inside the mould floor's surface (a
// penetration, not a leak), one two spacings deep in the floor and one deep in the side wall.
TEST(CastingMetrics, TellsPenetrationFromLeaks) {
  const postproc::CastingMetrics metrics(paper_cut_out_scene(), r0, layers, Vec<2>(-0.15, -0.1), Vec<2>(0.35, 0.65));
  ParticleSet<2> q;
  q.fluid_count = 4;
  q.position.resize(2, 4);
  q.position << 0.05, 0.05, 0.05, -0.012, 0.05, -0.2 * r0, -2 * r0, 0.1;
  q.mass = Eigen::VectorXd::Constant(4, 1.0);
  q.density = Eigen::VectorXd::Constant(4, 1.0);
  const auto s = metrics.sample(q);
  EXPECT_EQ(s.leaked, 2);
  EXPECT_NEAR(s.wall_penetration, 0.012, 1e-12);  // the side-wall particle, 12 mm from the cavity
  EXPECT_NEAR(s.front_y, -2 * r0, 1e-12);
}

}  // namespace
}  // namespace fibresph::geometry
