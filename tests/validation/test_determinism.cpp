// Results do not depend on the thread count beyond round-off (issue 7): the coarse square casting
// with fibres, 0.1 s on 1 and on 2 OpenMP threads. Measured: identical to the bit. Every OpenMP
// loop writes per-particle entries (the only reductions count particles), and Eigen's conjugate
// gradients sum their dot products serially, so no floating-point sum depends on the thread
// count. The gate is the 1e-9, which a parallel reduction added later would still meet.
#include <gtest/gtest.h>

#include <omp.h>

#include "support/scene_runner.hpp"

namespace fibresph {
namespace {

std::unique_ptr<Simulation<2>> casting_on(int threads, double until) {
  omp_set_num_threads(threads);
  auto sim = testing::make_simulation<2>("paper/square_gap50_uhpscc1.json", {"resolution.r0=0.01"});
  sim->advance(until);
  return sim;
}

TEST(Determinism, OneAndTwoThreadsAgreeToRoundOff) {
  const auto one = casting_on(1, 0.1);
  const auto two = casting_on(2, 0.1);
  omp_set_num_threads(1);
  EXPECT_EQ(one->step_count(), two->step_count());
  const auto& a = one->particles();
  const auto& b = two->particles();
  ASSERT_EQ(a.size(), b.size());
  const double scale = (one->settings().domain.upper - one->settings().domain.lower).norm();
  const double position = (a.position - b.position).cwiseAbs().maxCoeff() / scale;
  const double speed = (a.velocity - b.velocity).cwiseAbs().maxCoeff() / std::max(a.velocity.cwiseAbs().maxCoeff(), 1e-300);
  RecordProperty("position_difference", testing::scientific(position));
  RecordProperty("velocity_difference", testing::scientific(speed));
  EXPECT_LT(position, 1e-9);
}

}  // namespace
}  // namespace fibresph
