// Killing, stopping and resuming runs from the command line: a run killed (SIGKILL) at a random
// point after T and resumed ends with the particle arrays of the uninterrupted run, bit for bit;
// SIGTERM stops a run with a checkpoint and exit 130, and resume passes over a damaged newest
// checkpoint; a full disk ends a run with exit 4 and whole files. The uninterrupted run is the
// shared casting run (support/casting_run.hpp).
#include <gtest/gtest.h>

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <thread>

#include "io/checkpoint.hpp"
#include "io/run_folder.hpp"
#include "support/casting_run.hpp"
#include "support/scene_runner.hpp"
#include "support/test_files.hpp"

extern char** environ;

namespace fibresph::io {
namespace {

namespace fs = std::filesystem;
using testing::bytes_of;
using testing::casting_run_options;
using testing::casting_run_scene;
using testing::same_bits;
using testing::scratch;
using testing::shell;
using testing::write_bytes;

// Runs a shell command line that execs fibresph, so that signals reach fibresph itself.
pid_t spawn(const std::string& command) {
  pid_t pid;
  const std::string exec = "exec " + command;
  const char* argv[] = {"/bin/sh", "-c", exec.c_str(), nullptr};
  if (posix_spawn(&pid, "/bin/sh", nullptr, nullptr, const_cast<char**>(argv), environ) != 0) return -1;
  return pid;
}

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
  const fs::path dir = scratch("resume_kill"), whole = testing::casting_run_folder();
  const fs::path killed = dir / "killed";
  const pid_t pid = spawn(FIBRESPH_BINARY " run " + casting_run_scene() + " --out " + killed.string() + casting_run_options);
  ASSERT_GT(pid, 0);
  // T = 0.2 s: wait for its frame (and so its checkpoint), then kill at a random point after it,
  // within 80 % of the wall time the uninterrupted run took from T to its end (0.7 s at 1
  // thread in session 29), so that the kill lands before the end.
  const auto whole_metrics = read_csv(whole / "metrics.csv");
  const auto times = whole_metrics.values("time"), walls = whole_metrics.values("wall_seconds");
  const auto at_t = std::lower_bound(times.begin(), times.end(), 0.2 - 1e-9) - times.begin();
  const double after_t = walls.back() - walls[at_t];
  ASSERT_GT(after_t, 0.05) << "the run from T to its end is too short to be killed in";
  while (!lists_time(killed / "particles.pvd", 0.2)) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  std::mt19937 random(std::random_device{}());
  const int delay_ms = std::uniform_int_distribution<int>(0, static_cast<int>(800 * after_t))(random);
  std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  RecordProperty("kill_delay_ms", delay_ms);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run ended before the kill; the test did not test anything";
  ASSERT_EQ(shell(FIBRESPH_BINARY " resume " + killed.string() + " --threads 1 --quiet"), 0);
  expect_same_particles(last_frame(whole), last_frame(killed));
  // metrics.csv goes on where the checkpoint was: as many rows as the uninterrupted run.
  EXPECT_EQ(read_csv(killed / "metrics.csv").rows.size(), read_csv(whole / "metrics.csv").rows.size());
  fs::remove_all(dir);
}

TEST(Resume, SigtermStopsWithACheckpointAndExit130AndResumeFinishesTheRun) {
  const fs::path dir = scratch("resume_term"), whole = testing::casting_run_folder();
  const fs::path stopped = dir / "stopped";
  const pid_t pid = spawn(FIBRESPH_BINARY " run " + casting_run_scene() + " --out " + stopped.string() + casting_run_options +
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
  expect_same_particles(last_frame(whole), last_frame(stopped));
  fs::remove_all(dir);
}

// A stop between frames: its checkpoint carries amg_pcg's kept hierarchies (a frame's carries
// none: they start afresh at each frame), and the run resumed from it ends bit for bit as the
// uninterrupted one. SIGTERM comes a little after the frame at 0.1 s; should it land on a
// frame's step, whose checkpoint carries nothing, the run is stopped again, at most three times.
TEST(Resume, StoppedBetweenFramesResumesWithTheKeptHierarchiesBitForBit) {
  const fs::path dir = scratch("resume_between"), whole = testing::casting_run_folder();
  const fs::path stopped = dir / "stopped";
  bool carries = false;
  for (int attempt = 0; attempt < 3 && !carries; ++attempt) {
    fs::remove_all(stopped);
    const pid_t pid = spawn(FIBRESPH_BINARY " run " + casting_run_scene() + " --out " + stopped.string() + casting_run_options);
    ASSERT_GT(pid, 0);
    while (!lists_time(stopped / "particles.pvd", 0.1)) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    std::this_thread::sleep_for(std::chrono::milliseconds(30));
    ::kill(pid, SIGTERM);
    int status = 0;
    ::waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 130);
    const auto newest = read_checkpoint<2>(CheckpointStore(stopped).list().front());
    carries = !newest.state.pressure_preconditioner.empty() || !newest.state.viscous_preconditioner.empty();
  }
  ASSERT_TRUE(carries) << "three stops, none between frames with a hierarchy kept: the test tested nothing";
  ASSERT_EQ(shell(FIBRESPH_BINARY " resume " + stopped.string() + " --threads 1 --quiet"), 0);
  expect_same_particles(last_frame(whole), last_frame(stopped));
  EXPECT_EQ(read_csv(stopped / "metrics.csv").rows.size(), read_csv(whole / "metrics.csv").rows.size());
  fs::remove_all(dir);
}

// A full disk, simulated by a file-size limit (ulimit -f): metrics.csv grows past it in the middle
// of a run. The run ends with exit 4 and says so; every frame listed and the newest checkpoint
// read back whole, and resume finishes the run once there is room. The limit, 200 blocks of 512
// bytes in sh, is above the frames' checkpoints (24 kB; one written between frames would carry
// the kept hierarchies' matrices, 174 kB here) and below the 140 kB metrics.csv reaches at t = 3 s.
TEST(Resume, AWriteFailureEndsWithExit4AndLeavesWholeFiles) {
  const fs::path dir = scratch("resume_full");
  const fs::path run = dir / "run";
  const std::string channel = testing::example_path("poiseuille_bingham_2d.json") + " --out " + run.string() +
                              " --set resolution.r0=0.005 --set 'domain.max=[0.05,0.07]' --set 'walls.0.max=[0.05,0.05]'"
                              " --set 'fluid.0.max=[0.05,0.05]' --set time.end=3 --set output.interval=0.25 --threads 1 --quiet"
                              // the steps, and so the rows of metrics.csv, of the paper's CFL bound
                              " --set time.alpha1=0.1 --set time.cfl_speed=absolute";
  FILE* pipe = popen(("ulimit -f 200; exec " FIBRESPH_BINARY " run " + channel + " 2>&1").c_str(), "r");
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
  ASSERT_EQ(shell(FIBRESPH_BINARY " run " + casting_run_scene() + " --out " + (dir / "run").string() + casting_run_options +
                  " --set time.end=0.05"),
            0);
  fs::remove_all(dir / "run" / "checkpoint");
  EXPECT_EQ(shell(FIBRESPH_BINARY " resume " + (dir / "run").string() + " --quiet 2>/dev/null"), 2);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace fibresph::io
