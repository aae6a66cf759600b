// The casting run that the run-folder tests share (support/casting_run.hpp). Under ctest this test
// makes it, as the fixture the others require (FIXTURES_SETUP casting_run); run by hand, it checks
// the run its process made. Either way the run ends at the scene's end time with a frame per
// output interval and a checkpoint to resume from.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "io/checkpoint.hpp"
#include "io/run_folder.hpp"
#include "support/casting_run.hpp"

namespace fibresph::io {
namespace {

namespace fs = std::filesystem;

TEST(CastingRun, EndsAtItsEndTimeWithAFramePerIntervalAndACheckpoint) {
  if (const char* shared = std::getenv("FIBRESPH_CASTING_RUN")) {
    ASSERT_EQ(testing::make_casting_run(shared), 0);
  }
  const fs::path dir = testing::casting_run_folder();
  const auto frames = read_pvd(dir / "particles.pvd");
  ASSERT_EQ(frames.size(), 7u);  // t = 0, 0.1, ..., 0.6
  EXPECT_DOUBLE_EQ(frames.front().time, 0.0);
  EXPECT_NEAR(frames.back().time, testing::casting_run_end, 1e-12);
  EXPECT_FALSE(CheckpointStore(dir).list().empty());
  EXPECT_DOUBLE_EQ(read_csv(dir / "metrics.csv").values("time").back(), frames.back().time);
}

}  // namespace
}  // namespace fibresph::io
