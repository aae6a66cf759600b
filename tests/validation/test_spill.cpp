// Mix that leaves the domain (domain.outflow): the dam break of examples/dam_break_2d.json in a
// tank whose walls are only 0.1 m high, half the column's height, so that the collapsing column
// spills over the back wall and the run-up over the far one, falls past the walls' outsides and
// leaves the box through its floor. With outflow = spill the run goes on, the mix that left is
// counted, and mass in the box plus mass spilled is the mass at the start; a checkpoint carries
// the count. With outflow = stop the first particle to leave ends the run as unstable.
#include <gtest/gtest.h>

#include "support/scene_runner.hpp"

namespace fibresph {
namespace {

std::vector<std::string> low_walls(const std::string& outflow) {
  return {"resolution.r0=0.01", "walls.0.max=[0.5,0.1]", "domain.outflow=" + outflow};
}

double mix_mass(const ParticleSet<2>& p) { return p.mass.head(p.fluid_count).sum(); }

TEST(Spill, MixThatLeavesTheDomainIsCountedAndTheRestGoesOn) {
  auto sim = testing::make_simulation<2>("dam_break_2d.json", low_walls("spill"));
  const double start = mix_mass(sim->particles());
  const int particles = sim->particles().fluid_count;
  sim->advance(0.8);
  const auto& p = sim->particles();
  const double spilled = sim->last_record().spilled_fraction;
  RecordProperty("spilled_fraction", testing::scientific(spilled));
  EXPECT_GT(spilled, 0.02) << "the test spills nothing: it tests nothing";
  EXPECT_LT(spilled, 0.5);
  EXPECT_LT(p.fluid_count, particles);
  EXPECT_NEAR(mix_mass(p) + spilled * start, start, 1e-12 * start);
  EXPECT_NEAR(sim->state().spilled_mass, spilled * start, 1e-12 * start);
  for (int a = 0; a < p.fluid_count; ++a) EXPECT_TRUE(sim->settings().domain.contains(p.position.col(a))) << a;
}

TEST(Spill, AResumedRunGoesOnWithTheSpilledMassAsTheUninterruptedOne) {
  auto whole = testing::make_simulation<2>("dam_break_2d.json", low_walls("spill"));
  whole->advance(0.3);
  ASSERT_GT(whole->last_record().spilled_fraction, 0.0) << "no spill before the checkpoint";
  const SimulationState state = whole->state();
  Simulation<2> resumed(whole->settings(), whole->particles());
  resumed.restore(state);
  whole->advance(0.6);
  resumed.advance(0.6);
  EXPECT_EQ(resumed.particles().fluid_count, whole->particles().fluid_count);
  EXPECT_EQ(resumed.state().spilled_mass, whole->state().spilled_mass);
  EXPECT_EQ(resumed.state().start_mass, whole->state().start_mass);
  EXPECT_TRUE(resumed.particles().position.isApprox(whole->particles().position, 1e-12));
}

TEST(Spill, WithOutflowStopTheFirstParticleToLeaveEndsTheRun) {
  auto sim = testing::make_simulation<2>("dam_break_2d.json", low_walls("stop"));
  try {
    sim->advance(0.8);
    ADD_FAILURE() << "the run went on";
  } catch (const InstabilityError& error) {
    EXPECT_NE(std::string(error.what()).find("particles left the domain"), std::string::npos) << error.what();
  }
  EXPECT_EQ(sim->last_record().spilled_fraction, 0.0);
}

}  // namespace
}  // namespace fibresph
