// Checkpoints: a state written and read back is the same to the bit; truncated, corrupted and
// foreign files are refused with the reason and the previous good checkpoint is used. Killing,
// stopping and resuming runs: test_resume.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "io/checkpoint.hpp"
#include "io/run_folder.hpp"
#include "support/scene_runner.hpp"
#include "support/test_files.hpp"

namespace fibresph::io {
namespace {

namespace fs = std::filesystem;
using testing::bytes_of;
using testing::same_bits;
using testing::scratch;
using testing::write_bytes;

// A coarse casting with fibres, a few steps in, so that every array has been written to.
std::unique_ptr<Simulation<2>> casting_after_steps(int steps) {
  auto sim = testing::make_simulation<2>("paper/square_gap50_uhpscc1.json", {"resolution.r0=0.01"});
  for (int i = 0; i < steps; ++i) sim->step(1.0);
  return sim;
}

TEST(Checkpoint, ReadsBackTheStateBitForBit) {
  auto sim = casting_after_steps(5);
  SimulationState state = sim->state();
  state.frame = 3;
  state.next_frame = 0.123;
  state.opened = {true, false};
  state.resting_since = 0.01;
  state.symmetric_gradient = !state.symmetric_gradient;
  state.spilled_mass = 0.25;
  state.start_mass = 3.5;
  const fs::path dir = scratch("checkpoint_roundtrip");
  write_checkpoint(dir / "a.ckpt", "square", sim->particles(), state);
  const auto back = read_checkpoint<2>(dir / "a.ckpt");
  const auto& p = sim->particles();
  const auto& q = back.particles;
  EXPECT_EQ(back.scene_name, "square");
  EXPECT_EQ(back.state.time, state.time);
  EXPECT_EQ(back.state.step, 5);
  EXPECT_EQ(back.state.frame, 3);
  EXPECT_EQ(back.state.next_frame, 0.123);
  EXPECT_EQ(back.state.opened, state.opened);
  EXPECT_EQ(back.state.resting_since, 0.01);
  EXPECT_EQ(back.state.pressure_initialised, state.pressure_initialised);
  EXPECT_EQ(back.state.symmetric_gradient, state.symmetric_gradient);
  EXPECT_EQ(back.state.spilled_mass, 0.25);
  EXPECT_EQ(back.state.start_mass, 3.5);
  EXPECT_EQ(q.fluid_count, p.fluid_count);
  EXPECT_TRUE(same_bits(q.position, p.position));
  EXPECT_TRUE(same_bits(q.velocity, p.velocity));
  EXPECT_TRUE(same_bits(q.mass, p.mass));
  EXPECT_TRUE(same_bits(q.density, p.density));
  EXPECT_TRUE(same_bits(q.pressure, p.pressure));
  EXPECT_TRUE(same_bits(q.kind, p.kind));
  EXPECT_TRUE(same_bits(q.shear_rate, p.shear_rate));
  EXPECT_TRUE(same_bits(q.effective_viscosity, p.effective_viscosity));
  EXPECT_TRUE(same_bits(q.free_surface, p.free_surface));
  EXPECT_TRUE(same_bits(q.wall_normal, p.wall_normal));
  EXPECT_TRUE(same_bits(q.wall_depth, p.wall_depth));
  EXPECT_TRUE(same_bits(q.wall_index, p.wall_index));
  EXPECT_TRUE(same_bits(q.fibre_id, p.fibre_id));
  ASSERT_EQ(q.fibres.size(), p.fibres.size());
  ASSERT_FALSE(q.fibres.empty());
  EXPECT_EQ(q.fibres.back().second, p.fibres.back().second);
  EXPECT_EQ(q.fibres.back().length, p.fibres.back().length);
  fs::remove_all(dir);
}

// The rigid inclusions' arrays: which particles, their shape, the body's excess density.
TEST(Checkpoint, ReadsBackRigidInclusions) {
  auto sim = testing::make_simulation<2>("heavy_inclusion_2d.json", {"resolution.r0=0.01", "inclusions.0.radius=0.03"});
  for (int i = 0; i < 3; ++i) sim->step(1.0);
  const fs::path dir = scratch("checkpoint_inclusions");
  write_checkpoint(dir / "a.ckpt", "inclusion", sim->particles(), sim->state());
  const auto back = read_checkpoint<2>(dir / "a.ckpt");
  const auto& p = sim->particles();
  const auto& q = back.particles;
  ASSERT_EQ(q.inclusions.size(), 1u);
  EXPECT_EQ(q.inclusions[0].excess_density, p.inclusions[0].excess_density);
  EXPECT_TRUE(same_bits(q.inclusion_id, p.inclusion_id));
  EXPECT_TRUE(same_bits(q.inclusion_offset, p.inclusion_offset));
  EXPECT_TRUE(same_bits(q.position, p.position));
  fs::remove_all(dir);
}

// The exact yield's multiplier (particles.yield_stress) warm-starts the next step, so a run resumed
// from a checkpoint goes on as the uninterrupted one, bit for bit: the flowing film of
// examples/bingham_film_2d.json at 1.5 times its critical slope.
TEST(Checkpoint, CarriesTheYieldStressSoAResumedRunGoesOnBitForBit) {
  const std::vector<std::string> film = {"gravity=[1.3043,-9.7229]"};
  auto sim = testing::make_simulation<2>("bingham_film_2d.json", film);
  for (int i = 0; i < 4; ++i) sim->step(1.0);
  const fs::path dir = scratch("checkpoint_yield_stress");
  write_checkpoint(dir / "a.ckpt", "film", sim->particles(), sim->state());
  auto back = read_checkpoint<2>(dir / "a.ckpt");
  ASSERT_EQ(back.particles.yield_stress.size(), static_cast<std::size_t>(sim->particles().fluid_count));
  EXPECT_TRUE(same_bits(back.particles.yield_stress, sim->particles().yield_stress));
  Simulation<2> resumed(sim->settings(), std::move(back.particles));
  resumed.restore(back.state);
  for (int i = 0; i < 4; ++i) {
    sim->step(1.0);
    resumed.step(1.0);
  }
  EXPECT_TRUE(same_bits(resumed.particles().position, sim->particles().position));
  EXPECT_TRUE(same_bits(resumed.particles().velocity, sim->particles().velocity));
  fs::remove_all(dir);
}

// amg_pcg keeps its multigrid hierarchies from step to step (the PPE's and the viscous system's):
// a checkpoint carries them, and the resumed run's steps are the uninterrupted run's to the bit.
TEST(Checkpoint, CarriesTheKeptMultigridSoAResumedRunGoesOnBitForBit) {
  const std::vector<std::string> amg = {"resolution.r0=0.01", "pressure.solver=amg_pcg", "viscosity.solver=amg_pcg"};
  auto sim = testing::make_simulation<2>("paper/square_gap50_uhpscc1.json", amg);
  for (int i = 0; i < 6; ++i) sim->step(1.0);
  const fs::path dir = scratch("checkpoint_multigrid");
  const SimulationState state = sim->state();
  ASSERT_FALSE(state.pressure_preconditioner.empty()) << "no PPE hierarchy kept: the test would test nothing";
  ASSERT_FALSE(state.viscous_preconditioner.empty()) << "no viscous hierarchy kept: the test would test nothing";
  write_checkpoint(dir / "a.ckpt", "square", sim->particles(), state);
  auto back = read_checkpoint<2>(dir / "a.ckpt");
  EXPECT_EQ(back.state.pressure_preconditioner.value, state.pressure_preconditioner.value);
  EXPECT_EQ(back.state.pressure_preconditioner.fresh_iterations, state.pressure_preconditioner.fresh_iterations);
  EXPECT_EQ(back.state.viscous_preconditioner.column, state.viscous_preconditioner.column);
  Simulation<2> resumed(sim->settings(), std::move(back.particles));
  resumed.restore(back.state);
  for (int i = 0; i < 6; ++i) {
    sim->step(1.0);
    resumed.step(1.0);
    EXPECT_EQ(resumed.last_record().ppe_iterations, sim->last_record().ppe_iterations) << "step " << i;
  }
  EXPECT_TRUE(same_bits(resumed.particles().position, sim->particles().position));
  EXPECT_TRUE(same_bits(resumed.particles().velocity, sim->particles().velocity));
  fs::remove_all(dir);
}

std::string refusal(const fs::path& path, int dimension = 2) {
  try {
    if (dimension == 2)
      read_checkpoint<2>(path);
    else
      read_checkpoint<3>(path);
  } catch (const CheckpointError& error) {
    return error.what();
  }
  return "accepted";
}

// A kept matrix whose rows or columns do not fit would send hypre past its arrays: refused.
TEST(Checkpoint, AKeptMatrixThatIsNotWholeIsRefused) {
  auto sim = casting_after_steps(1);
  const fs::path dir = scratch("checkpoint_kept_matrix");
  const auto refused = [&](std::vector<int> start, std::vector<int> column, std::vector<double> value) {
    SimulationState state = sim->state();
    state.pressure_preconditioner = {};
    state.pressure_preconditioner.row_start = std::move(start);
    state.pressure_preconditioner.column = std::move(column);
    state.pressure_preconditioner.value = std::move(value);
    write_checkpoint(dir / "bad.ckpt", "square", sim->particles(), state);
    return refusal(dir / "bad.ckpt");
  };
  const std::string whole = "not a whole 2-row matrix";
  EXPECT_NE(refused({0, 2, 3}, {0, 1, 2}, {4, -1, 4}).find(whole), std::string::npos);  // column 2 of 2 rows
  EXPECT_NE(refused({0, 2, 3}, {0, 1, 0}, {4, -1, 4}).find(whole), std::string::npos);  // row 1 without its diagonal first
  EXPECT_NE(refused({0, 2, 2}, {0, 1}, {4, -1}).find(whole), std::string::npos);        // an empty row
  EXPECT_NE(refused({0, 3, 2}, {0, 1, 1}, {4, -1, 4}).find(whole), std::string::npos);  // rows out of order
  EXPECT_NE(refused({0, 2, 4}, {0, 1, 1}, {4, -1, 4}).find(whole), std::string::npos);  // fewer entries than rows say
  EXPECT_NE(refused({0, 1, 2}, {0, 1}, {4, NAN}).find("non-finite"), std::string::npos);
  EXPECT_EQ(refused({0, 2, 3}, {0, 1, 1}, {4, -1, 4}), "accepted");  // a whole one passes
  fs::remove_all(dir);
}

TEST(Checkpoint, DamagedOrForeignFilesAreRefusedWithTheReason) {
  auto sim = casting_after_steps(1);
  const fs::path dir = scratch("checkpoint_damage");
  const fs::path good = dir / "good.ckpt";
  write_checkpoint(good, "square", sim->particles(), sim->state());
  const std::string bytes = bytes_of(good);

  write_bytes(dir / "truncated.ckpt", bytes.substr(0, bytes.size() - 1000));
  EXPECT_NE(refusal(dir / "truncated.ckpt").find("truncated"), std::string::npos);
  std::string flipped = bytes;
  flipped[bytes.size() / 2] ^= 0x10;
  write_bytes(dir / "flipped.ckpt", flipped);
  EXPECT_NE(refusal(dir / "flipped.ckpt").find("checksum mismatch"), std::string::npos);
  std::string version = bytes;
  version[8] = 99;
  write_bytes(dir / "version.ckpt", version);
  EXPECT_NE(refusal(dir / "version.ckpt").find("format version 99"), std::string::npos);
  write_bytes(dir / "text.ckpt", "{\"not\": \"a checkpoint\"}");
  EXPECT_NE(refusal(dir / "text.ckpt").find("not a fibresph checkpoint"), std::string::npos);
  EXPECT_NE(refusal(good, 3).find("a 2D checkpoint, the run is 3D"), std::string::npos);
  EXPECT_NE(refusal(dir / "flipped.ckpt").find("flipped.ckpt"), std::string::npos);  // names the file
  fs::remove_all(dir);
}

TEST(Checkpoint, StoreKeepsTheNewestAndFallsBackPastADamagedOne) {
  auto sim = casting_after_steps(1);
  const fs::path dir = scratch("checkpoint_store");
  CheckpointStore store(dir, 3);
  SimulationState state = sim->state();
  fs::path newest;
  for (long step : {10, 20, 30, 40}) {
    state.step = step;
    newest = store.save("square", sim->particles(), state);
  }
  const auto files = store.list();
  ASSERT_EQ(files.size(), 3u);  // step 10 was pruned
  EXPECT_EQ(files.front().filename(), "step_0000000040.ckpt");
  std::string bytes = bytes_of(newest);
  write_bytes(newest, bytes.substr(0, bytes.size() / 2));  // a kill during a copy, a full disk
  std::vector<std::string> refused;
  const auto used = store.newest_valid<2>(&refused);
  EXPECT_EQ(used.state.step, 30);
  ASSERT_EQ(refused.size(), 1u);
  EXPECT_NE(refused[0].find("step_0000000040.ckpt"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace fibresph::io
