// Checkpoints: a state written and read back is the same to the bit; truncated, corrupted and
// foreign files are refused with the reason and the previous good checkpoint is used; a run
// killed (SIGKILL) at a random point after T and resumed ends with the particle arrays of the
// uninterrupted run, bit for bit; SIGTERM stops a run with a checkpoint and exit 130.
#include <gtest/gtest.h>

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <thread>

#include "io/checkpoint.hpp"
#include "io/run_folder.hpp"
#include "support/scene_runner.hpp"

extern char** environ;

namespace fibresph::io {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("fibresph_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// A coarse casting with fibres, a few steps in, so that every array has been written to.
std::unique_ptr<Simulation<2>> casting_after_steps(int steps) {
  auto sim = testing::make_simulation<2>("paper/square_gap50_uhpscc1.json", {"resolution.r0=0.01"});
  for (int i = 0; i < steps; ++i) sim->step(1.0);
  return sim;
}

template <class A>
bool same_bits(const A& a, const A& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(*a.data()) * a.size()) == 0;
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

std::string bytes_of(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
void write_bytes(const fs::path& path, const std::string& bytes) { std::ofstream(path, std::ios::binary) << bytes; }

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
  version[8] = 7;
  write_bytes(dir / "version.ckpt", version);
  EXPECT_NE(refusal(dir / "version.ckpt").find("format version 7"), std::string::npos);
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

// ---- the command line: kill, stop, resume ----

// Runs a shell command line that execs fibresph, so that signals reach fibresph itself.
pid_t spawn(const std::string& command) {
  pid_t pid;
  const std::string exec = "exec " + command;
  const char* argv[] = {"/bin/sh", "-c", exec.c_str(), nullptr};
  if (posix_spawn(&pid, "/bin/sh", nullptr, nullptr, const_cast<char**>(argv), environ) != 0) return -1;
  return pid;
}

int shell(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

const std::string run_options =
    " --set resolution.r0=0.01 --set time.end=0.4 --set output.interval=0.1 --threads 1 --quiet";
std::string scene() { return testing::example_path("paper/square_gap50_uhpscc1.json"); }

bool lists_time(const fs::path& pvd, double time) {
  try {
    for (const auto& e : read_pvd(pvd))
      if (std::abs(e.time - time) < 1e-9) return true;
  } catch (const RunFolderError&) {
  }
  return false;
}

void expect_same_particles(const fs::path& a, const fs::path& b) {
  const auto pa = read_vtu(a), pb = read_vtu(b);
  ASSERT_EQ(pa.points, pb.points);
  EXPECT_TRUE(same_bits(pa.positions, pb.positions));
  ASSERT_EQ(pa.arrays.size(), pb.arrays.size());
  for (std::size_t i = 0; i < pa.arrays.size(); ++i)
    EXPECT_TRUE(same_bits(pa.arrays[i].values, pb.arrays[i].values)) << pa.arrays[i].name;
}

fs::path last_frame(const fs::path& dir) { return dir / read_pvd(dir / "particles.pvd").back().file; }

TEST(Resume, KilledAtARandomPointAfterTAndResumedEndsBitForBitAsTheUninterruptedRun) {
  const fs::path dir = scratch("resume_kill");
  // 2T = 0.6 s: the 0.4 s after T take seconds, so the kill lands before the end.
  const std::string options = run_options + " --set time.end=0.6";
  ASSERT_EQ(shell(FIBRESPH_BINARY " run " + scene() + " --out " + (dir / "whole").string() + options), 0);
  const fs::path killed = dir / "killed";
  const pid_t pid = spawn(FIBRESPH_BINARY " run " + scene() + " --out " + killed.string() + options);
  ASSERT_GT(pid, 0);
  // T = 0.2 s: wait for its frame (and so its checkpoint), then kill at a random point after it.
  while (!lists_time(killed / "particles.pvd", 0.2)) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  std::mt19937 random(std::random_device{}());
  const int delay_ms = std::uniform_int_distribution<int>(0, 1200)(random);
  std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  RecordProperty("kill_delay_ms", delay_ms);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run ended before the kill; the test did not test anything";
  ASSERT_EQ(shell(FIBRESPH_BINARY " resume " + killed.string() + " --threads 1 --quiet"), 0);
  expect_same_particles(last_frame(dir / "whole"), last_frame(killed));
  // metrics.csv goes on where the checkpoint was: as many rows as the uninterrupted run.
  EXPECT_EQ(read_csv(killed / "metrics.csv").rows.size(), read_csv(dir / "whole" / "metrics.csv").rows.size());
  fs::remove_all(dir);
}

TEST(Resume, SigtermStopsWithACheckpointAndExit130AndResumeFinishesTheRun) {
  const fs::path dir = scratch("resume_term");
  ASSERT_EQ(shell(FIBRESPH_BINARY " run " + scene() + " --out " + (dir / "whole").string() + run_options), 0);
  const fs::path stopped = dir / "stopped";
  const pid_t pid = spawn(FIBRESPH_BINARY " run " + scene() + " --out " + stopped.string() + run_options +
                          " 2> " + (dir / "stderr.txt").string());
  while (!lists_time(stopped / "particles.pvd", 0.1)) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ::kill(pid, SIGTERM);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  std::ifstream in(dir / "stderr.txt");
  const std::string said((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(said.find("fibresph resume " + stopped.string()), std::string::npos) << said;
  // A damaged newest checkpoint: resume says so and takes the one before.
  const auto newest = CheckpointStore(stopped).list().front();
  std::string bytes = bytes_of(newest);
  bytes[bytes.size() / 3] ^= 0x01;
  write_bytes(newest, bytes);
  FILE* pipe = popen((FIBRESPH_BINARY " resume " + stopped.string() + " --threads 1 --quiet 2>&1").c_str(), "r");
  std::string output;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe)) output += buffer;
  EXPECT_EQ(WEXITSTATUS(pclose(pipe)), 0);
  EXPECT_NE(output.find("checksum mismatch"), std::string::npos) << output;
  expect_same_particles(last_frame(dir / "whole"), last_frame(stopped));
  fs::remove_all(dir);
}

// A full disk, simulated by a file-size limit (ulimit -f): metrics.csv grows past it in the middle
// of a run. The run ends with exit 4 and says so; every frame listed and the newest checkpoint
// read back whole, and resume finishes the run once there is room.
TEST(Resume, AWriteFailureEndsWithExit4AndLeavesWholeFiles) {
  const fs::path dir = scratch("resume_full");
  const fs::path run = dir / "run";
  const std::string channel = testing::example_path("poiseuille_bingham_2d.json") + " --out " + run.string() +
                              " --set resolution.r0=0.005 --set 'domain.max=[0.05,0.07]' --set 'walls.0.max=[0.05,0.05]'"
                              " --set 'fluid.0.max=[0.05,0.05]' --set time.end=3 --set output.interval=0.25 --threads 1 --quiet";
  FILE* pipe = popen(("ulimit -f 128; exec " FIBRESPH_BINARY " run " + channel + " 2>&1").c_str(), "r");
  std::string said;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe)) said += buffer;
  EXPECT_EQ(WEXITSTATUS(pclose(pipe)), 4) << said;
  EXPECT_NE(said.find("writing the run failed"), std::string::npos) << said;
  EXPECT_NE(said.find("metrics.csv"), std::string::npos) << said;
  const auto frames = read_pvd(run / "particles.pvd");
  ASSERT_GE(frames.size(), 2u);
  EXPECT_LT(frames.back().time, 3.0);
  for (const auto& frame : frames) EXPECT_GT(read_vtu(run / frame.file).points, 0) << frame.file;
  const auto checkpoint = CheckpointStore(run).newest_valid<2>();
  EXPECT_GT(checkpoint.state.time, 0.0);
  ASSERT_EQ(shell(FIBRESPH_BINARY " resume " + run.string() + " --threads 1 --quiet"), 0);
  EXPECT_DOUBLE_EQ(read_pvd(run / "particles.pvd").back().time, 3.0);
  const auto metrics = read_csv(run / "metrics.csv");  // the row cut short is gone
  EXPECT_DOUBLE_EQ(metrics.values("time").back(), 3.0);
  fs::remove_all(dir);
}

TEST(Resume, AFolderWithoutARunOrCheckpointIsRefused) {
  const fs::path dir = scratch("resume_none");
  EXPECT_EQ(shell(FIBRESPH_BINARY " resume " + dir.string() + " --quiet 2>/dev/null"), 2);
  ASSERT_EQ(shell(FIBRESPH_BINARY " run " + scene() + " --out " + (dir / "run").string() + run_options +
                  " --set time.end=0.05"),
            0);
  fs::remove_all(dir / "run" / "checkpoint");
  EXPECT_EQ(shell(FIBRESPH_BINARY " resume " + (dir / "run").string() + " --quiet 2>/dev/null"), 2);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace fibresph::io
