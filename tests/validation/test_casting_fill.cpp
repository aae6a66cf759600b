// A coarse hopper-to-mould fill (examples/paper/square_gap50_uhpscc1.json at r0 = 10 mm): no mix
// particle leaks through the mould, the hopper, its outlet lips or the cut-out, mass is conserved
// exactly, the mould ends up holding the hopper's mix, and a gate holds the mix until it opens.
#include <gtest/gtest.h>

#include "postproc/casting_metrics.hpp"
#include "support/scene_runner.hpp"

namespace fibresph {
namespace {

struct Fill {
  std::unique_ptr<Simulation<2>> sim;
  std::unique_ptr<postproc::CastingMetrics> metrics;
};

Fill coarse_fill(const std::string& scene, std::vector<std::string> overrides) {
  overrides.push_back("resolution.r0=0.01");
  // At this coarse resolution the default CFL coefficient 0.1 is not stable through the filling:
  // the mix in the mould blows up at 0.77-0.95 s (caught by the runaway-speed guard), with or
  // without these checkpoints; half of it, or no free-surface Laplacian correction, is stable.
  overrides.push_back("time.alpha1=0.05");
  const io::Scene s = io::load_scene(testing::example_path(scene), overrides);
  auto setup = io::make_setup<2>(s);
  Fill fill;
  fill.sim = std::make_unique<Simulation<2>>(setup.settings, geometry::seed_particles(setup.seeding));
  fill.metrics = std::make_unique<postproc::CastingMetrics>(setup.seeding.casting, setup.seeding.r0, setup.seeding.layers,
                                                            setup.settings.domain.lower, setup.settings.domain.upper);
  return fill;
}

struct CastingCase {
  const char* name;
  const char* scene;
  std::vector<std::string> overrides;
  friend void PrintTo(const CastingCase& c, std::ostream* os) { *os << c.scene; }
};

class CastingFill : public ::testing::TestWithParam<CastingCase> {};

TEST_P(CastingFill, LosesNoParticleAndFillsTheMould) {
  auto fill = coarse_fill(GetParam().scene, GetParam().overrides);
  auto& sim = *fill.sim;
  const int fluid = sim.particles().fluid_count;
  const double mass = sim.particles().mass.head(fluid).sum();
  const auto start = fill.metrics->sample(sim.particles());
  EXPECT_GE(start.hopper_mass, 0.99 * mass);
  EXPECT_EQ(start.leaked, 0);
  postproc::CastingSample s;
  double penetration = 0.0;
  for (double t = 0.05; t <= 2.0 + 1e-9; t += 0.05) {
    sim.advance(t);
    s = fill.metrics->sample(sim.particles());
    penetration = std::max(penetration, s.wall_penetration);
    ASSERT_EQ(s.leaked, 0) << "t = " << t;
    ASSERT_EQ(sim.particles().fluid_count, fluid);
    ASSERT_LE(max_fibre_length_error(sim.particles(), sim.settings().domain), 1e-5) << "t = " << t;
    ASSERT_EQ(s.fibres_crossing_walls, 0) << "t = " << t;
  }
  RecordProperty("wall_penetration_r0", testing::scientific(penetration / 0.01));
  EXPECT_EQ(sim.particles().mass.head(fluid).sum(), mass);  // exactly: particles carry fixed masses
  const double in_mould = s.mould_fill_fraction * fill.metrics->cavity_area() * sim.settings().density;
  RecordProperty("mould_fill_fraction", testing::scientific(s.mould_fill_fraction));
  RecordProperty("hopper_mass_left", testing::scientific(s.hopper_mass / mass));
  RecordProperty("mass_in_mould", testing::scientific(in_mould / mass));
  // The yield stress keeps a layer of about tau0 / (rho g sin theta) = 9 mm on the hopper's
  // no-slip sides, one particle row at this resolution: 18 % (square) and 15 % (cut-out) of the
  // mix is still in the hopper at t = 2 s, 77 % in the mould, the rest dripping from the hopper.
  EXPECT_LE(s.hopper_mass, 0.25 * mass) << "the hopper has not emptied";
  EXPECT_GE(in_mould, 0.7 * mass);
  EXPECT_GE(in_mould + s.hopper_mass, 0.9 * mass) << "mix stuck between hopper and mould";
}

// The square casting carries its 2.5 % of fibres (68 at this resolution, a third of the mix's
// particles). The cut-out casting runs without them: with fibres this coarse case blows up at
// 1.53 s at the free surface next to the mould wall (at 0.89 s with alpha1 = 0.03; the same
// per-step instability as the coarse casting at alpha1 = 0.1, docs/validation.md); at the
// scenes' own r0 = 5 mm it does not.
INSTANTIATE_TEST_SUITE_P(Paper, CastingFill,
                         ::testing::Values(CastingCase{"square", "paper/square_gap50_uhpscc1.json", {}},
                                           CastingCase{"cutout", "paper/cutout_gap100_uhpscc2.json",
                                                       {"fibres.volume_fraction=0"}}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(CastingGate, HoldsTheMixUntilItOpens) {
  auto fill = coarse_fill("paper/square_gap50_uhpscc1.json", {"hoppers.0.gate_open_time=0.1"});
  auto& sim = *fill.sim;
  const int boundary = sim.particles().boundary_count();
  const double outlet_y = 0.25;
  sim.advance(0.099);
  auto closed = fill.metrics->sample(sim.particles());
  EXPECT_GT(closed.front_y, outlet_y) << "mix below the closed gate";
  sim.advance(0.3);
  EXPECT_LT(sim.particles().boundary_count(), boundary) << "the gate did not open";
  auto open = fill.metrics->sample(sim.particles());
  EXPECT_LT(open.front_y, outlet_y - 0.05);
  EXPECT_EQ(open.leaked, 0);
}

// The 3D slice (examples/casting_slice_3d.json): the mix starts through the outlet lips of the
// extruded hopper without a particle leaking into a wall, and the mass stays exact.
TEST(CastingFill3D, MixLeavesTheHopperWithoutLeaking) {
  const io::Scene s = io::load_scene(testing::example_path("casting_slice_3d.json"));
  auto setup = io::make_setup<3>(s);
  Simulation<3> sim(setup.settings, geometry::seed_particles(setup.seeding));
  const auto& d = setup.settings.domain;
  const postproc::CastingMetrics metrics(setup.seeding.casting, setup.seeding.r0, setup.seeding.layers,
                                         Vec<2>(d.lower[0], d.lower[2]), Vec<2>(d.upper[0], d.upper[2]),
                                         d.upper[1] - d.lower[1]);
  const int fluid = sim.particles().fluid_count;
  const double mass = sim.particles().mass.head(fluid).sum();
  const double hopper = metrics.sample(sim.particles()).hopper_mass;
  EXPECT_NEAR(hopper, mass, 1e-9 * mass);
  postproc::CastingSample sample;
  for (double t = 0.05; t <= 0.15 + 1e-9; t += 0.05) {
    sim.advance(t);
    sample = metrics.sample(sim.particles());
    ASSERT_EQ(sample.leaked, 0) << "t = " << t;
  }
  EXPECT_EQ(sim.particles().fluid_count, fluid);
  EXPECT_EQ(sim.particles().mass.head(fluid).sum(), mass);
  EXPECT_LT(sample.front_y, 0.3 - 0.03) << "the mix has not left the outlet";
  EXPECT_LT(sample.hopper_mass, mass);
  RecordProperty("wall_penetration_r0", testing::scientific(sample.wall_penetration / setup.seeding.r0));
}

}  // namespace
}  // namespace fibresph
