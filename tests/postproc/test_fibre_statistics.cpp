// Fibres against wall distance and across sections, on hand-built fibre sets with known answers,
// in the paper's 200 x 200 mm mould with and without its 90 mm cut-out.
#include <gtest/gtest.h>

#include <cmath>

#include "postproc/fibre_statistics.hpp"
#include "postproc/mould_walls.hpp"

namespace fibresph::postproc {
namespace {

constexpr double pi = 3.14159265358979323846;

geometry::Casting2D paper_mould(bool cutout) {
  geometry::Casting2D c;
  c.moulds.push_back({"mould", Vec<2>(0.0, 0.0), Vec<2>(0.2, 0.2)});
  if (cutout) c.cutouts.push_back({"cutout", Vec<2>(0.1, 0.1), 0.045});
  return c;
}

FibreSet fibres_of(const std::vector<std::pair<Eigen::Vector3d, double>>& centres_and_angles) {
  FibreSet f;
  f.dimension = 2;
  for (const auto& [c, degrees] : centres_and_angles) {
    const Eigen::Vector3d h = 0.5 * f.length * Eigen::Vector3d(std::cos(degrees * pi / 180), std::sin(degrees * pi / 180), 0);
    f.first.push_back(c - h);
    f.second.push_back(c + h);
  }
  return f;
}

TEST(MouldWalls, DistanceAndNormalToSidesFloorAndCutOut) {
  const MouldWalls walls(paper_mould(true), 2);
  auto n = walls.nearest({0.03, 0.18, 0});
  EXPECT_NEAR(n.distance, 0.03, 1e-15);
  EXPECT_NEAR(n.normal.x(), 1.0, 1e-15);
  n = walls.nearest({0.1, 0.01, 0});
  EXPECT_NEAR(n.distance, 0.01, 1e-15);
  EXPECT_NEAR(n.normal.y(), 1.0, 1e-15);
  n = walls.nearest({0.1, 0.16, 0});  // above the cut-out; the mould's top is open, not a wall
  EXPECT_NEAR(n.distance, 0.015, 1e-15);
  EXPECT_NEAR(n.normal.y(), 1.0, 1e-15);
  EXPECT_FALSE(walls.in_cavity({0.1, 0.12, 0}));  // inside the cut-out
  EXPECT_TRUE(walls.in_cavity({0.1, 0.16, 0}));
  EXPECT_FALSE(walls.in_cavity({0.1, 0.25, 0}));  // above the mould
}

TEST(WallDistanceStatistics, BandAreasMatchTheGeometry) {
  const double w = 0.005;
  const auto plain = wall_distance_statistics({}, {}, MouldWalls(paper_mould(false), 2), w, 0.03);
  // The first band along the sides and floor: 3 x 0.2 x w, less the two corner squares counted twice.
  EXPECT_NEAR(plain.bins[0].cavity_area, 3 * 0.2 * w - 2 * w * w, 1e-3 * plain.bins[0].cavity_area);
  const auto cut = wall_distance_statistics({}, {}, MouldWalls(paper_mould(true), 2), w, 0.03);
  const double ring = pi * ((0.045 + w) * (0.045 + w) - 0.045 * 0.045);
  EXPECT_NEAR(cut.bins[0].cavity_area, 3 * 0.2 * w - 2 * w * w + ring, 5e-3 * cut.bins[0].cavity_area);
  double total = 0.0;
  for (const auto& b : cut.bins) total += b.cavity_area;
  EXPECT_NEAR(total, 0.04 - pi * 0.045 * 0.045, 5e-3 * total);
}

TEST(WallDistanceStatistics, HandBuiltFibresLandInTheirBins) {
  const MouldWalls walls(paper_mould(false), 2);
  // Two fibres 12 mm from the left side (across it and along it), one in the middle, one in the
  // hopper above the mould (not counted).
  const auto fibres = fibres_of({{{0.012, 0.1, 0}, 0}, {{0.012, 0.15, 0}, 90}, {{0.1, 0.1, 0}, 45}, {{0.1, 0.3, 0}, 0}});
  MixSample mix;
  mix.dimension = 2;
  mix.particle_volume = 2.5e-5;  // a 5 mm lattice, 2.5 mm from the walls
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 40; ++j) mix.positions.emplace_back(0.0025 + 0.005 * i, 0.0025 + 0.005 * j, 0);
  const auto s = wall_distance_statistics(fibres, mix, walls, 0.005, 0.03);
  EXPECT_EQ(s.fibres_in_moulds, 3);
  ASSERT_EQ(s.bins.size(), 20u);
  EXPECT_EQ(s.bins[2].fibres, 2);  // 10-15 mm
  EXPECT_NEAR(s.bins[2].wall_normal_factor, 0.5, 1e-12);  // one across the wall (1), one along it (0)
  EXPECT_NEAR(s.bins[2].orientation_factor[0], 0.5, 1e-12);
  EXPECT_EQ(s.bins[19].fibres, 1);  // 95-100 mm: the middle
  EXPECT_NEAR(s.bins[19].orientation_factor[1], std::sqrt(0.5), 1e-12);
  EXPECT_TRUE(std::isnan(s.bins[0].wall_normal_factor));  // no fibres there: no value
  EXPECT_NEAR(s.near_fibre_share, 2.0 / 3.0, 1e-15);
  // The lattice's mix within 30 mm of the sides and floor: all but 28 x 34 of its 1600 particles.
  EXPECT_NEAR(s.near_mix_share, (1600.0 - 28 * 34) / 1600.0, 1e-12);
  // The mould's area within 30 mm of its sides and floor: 1 - 0.14 x 0.17 / 0.04.
  EXPECT_NEAR(s.near_area_share, 1.0 - 0.14 * 0.17 / 0.04, 1e-3);
  double share = 0.0;
  for (const auto& b : s.bins) share += b.mix_share;
  EXPECT_NEAR(share, 1.0, 1e-12);
  EXPECT_NEAR(s.bins[2].fibres_per_area, 2 / s.bins[2].mix_area, 1e-9);
}

TEST(SectionCrossing, CountsFibresAndTheirCosineToTheNormal) {
  const MouldWalls walls(paper_mould(false), 2);
  const Section mid{"mid", {0.1, 0.1, 0}, {0, 1, 0}};
  // Across it: vertical at x = 50 mm (cos 1), at 45 degrees at x = 150 mm (cos 0.707). Not across
  // it: horizontal just above, and a vertical one outside the mould.
  const auto fibres = fibres_of({{{0.05, 0.1, 0}, 90}, {{0.15, 0.1, 0}, 45}, {{0.1, 0.101, 0}, 0}, {{0.25, 0.1, 0}, 90}});
  const auto c = section_crossing(fibres, walls, mid);
  EXPECT_NEAR(c.size, 0.2, 2e-4);
  EXPECT_EQ(c.fibres, 2);
  EXPECT_NEAR(c.per_size, 2 / c.size, 1e-12);
  EXPECT_NEAR(c.mean_cos, 0.5 * (1.0 + std::sqrt(0.5)), 1e-12);
  // Through the cut-out: its 90 mm are no part of the section, and a fibre there is not counted.
  const MouldWalls cut(paper_mould(true), 2);
  const auto through = section_crossing(fibres_of({{{0.05, 0.1, 0}, 90}, {{0.1, 0.1, 0}, 90}}), cut, mid);
  EXPECT_NEAR(through.size, 0.11, 2e-4);
  EXPECT_EQ(through.fibres, 1);
  // No crossings: the mean cosine is not a number rather than a zero that looks like data.
  EXPECT_TRUE(std::isnan(section_crossing(fibres_of({{{0.1, 0.15, 0}, 0}}), walls, mid).mean_cos));
}

TEST(SectionCrossing, DefaultSectionsCutEachMouldThroughItsMiddle) {
  const auto sections = default_sections(paper_mould(false), 2);
  ASSERT_EQ(sections.size(), 2u);
  EXPECT_EQ(sections[0].name, "mould_mid_height");
  EXPECT_NEAR(sections[0].point.y(), 0.1, 1e-15);
  EXPECT_NEAR(sections[0].normal.y(), 1.0, 1e-15);
  EXPECT_NEAR(sections[1].normal.x(), 1.0, 1e-15);
}

}  // namespace
}  // namespace fibresph::postproc
