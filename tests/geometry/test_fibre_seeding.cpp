// Fibre seeding (issue 4): every fibre exactly one length long, wholly inside the mix, ends taken
// from the mix's own particles (volume and mass kept: an end is a parcel of mix, the fibre's
// excess weight a force, at every r0); the count from
// the volume fraction; directions isotropic (<|cos theta|> = 2/pi in 2D, 1/2 in 3D; a = I/D);
// the same seed gives the same fibres.
#include <gtest/gtest.h>

#include <cmath>

#include "geometry/input_error.hpp"
#include "geometry/seeding.hpp"
#include "sim/fibres.hpp"

namespace fibresph::geometry {
namespace {

constexpr double pi = 3.14159265358979323846;

template <int D>
ParticleSet<D> block_with_fibres(double side, double r0, const FibreSeeding& fibres) {
  SeedingInput<D> input;
  input.r0 = r0;
  input.density = 2411.0;
  input.fluid.push_back({Vec<D>::Zero(), Vec<D>::Constant(side), Vec<D>::Zero()});
  input.fibres = fibres;
  return seed_particles(input);
}

template <int D>
void expect_isotropic(const ParticleSet<D>& q) {
  double mean_abs_cos = 0.0;
  Mat<D> a = Mat<D>::Zero();
  for (const auto& fibre : q.fibres) {
    const Vec<D> e = fibre_direction(q, Domain<D>{}, fibre);
    mean_abs_cos += std::abs(e[0]);
    a += e * e.transpose();
  }
  mean_abs_cos /= q.fibres.size();
  a /= static_cast<double>(q.fibres.size());
  ::testing::Test::RecordProperty("mean_abs_cos_x", std::to_string(mean_abs_cos));
  EXPECT_NEAR(mean_abs_cos, D == 2 ? 2.0 / pi : 0.5, 0.01);
  EXPECT_LE((a - Mat<D>::Identity() / D).cwiseAbs().maxCoeff(), 0.01) << a;
}

TEST(FibreSeeding, TenThousandFibresAreIsotropicIn2D) {
  FibreSeeding fibres;
  fibres.count = 10000;
  const auto q = block_with_fibres<2>(3.0, 0.01, fibres);
  ASSERT_EQ(q.fibres.size(), 10000u);
  expect_isotropic(q);
}

TEST(FibreSeeding, TenThousandFibresAreIsotropicIn3D) {
  FibreSeeding fibres;
  fibres.count = 10000;
  const auto q = block_with_fibres<3>(0.5, 0.01, fibres);
  ASSERT_EQ(q.fibres.size(), 10000u);
  expect_isotropic(q);
}

TEST(FibreSeeding, FibresAreExactRigidPairsOfMixParticlesInsideTheMix) {
  FibreSeeding fibres;
  fibres.volume_fraction = 0.025;
  constexpr double side = 0.2, r0 = 0.005;
  const auto q = block_with_fibres<2>(side, r0, fibres);
  // 2.5 % of 0.04 m^2 in strips of 30 mm x 0.5 mm: 67 fibres.
  EXPECT_EQ(static_cast<int>(q.fibres.size()), static_cast<int>(std::lround(0.025 * side * side / (0.03 * 5e-4))));
  EXPECT_EQ(q.fluid_count, 40 * 40);  // the ends replace mix particles: the particle count and volume stay
  // Each end: its parcel of mix; the steel beyond the mix it displaces is the predictor's force.
  const double half = 0.5 * 0.03 * 5e-4;
  const double end_mass = 2411.0 * r0 * r0;
  EXPECT_DOUBLE_EQ(fibre_end_excess_mass<2>(fibres, 2411.0), (7850.0 - 2411.0) * half);
  int ends = 0;
  for (int a = 0; a < q.fluid_count; ++a) {
    if (q.kind[a] != ParticleKind::fibre) {
      EXPECT_EQ(q.fibre_id[a], -1);
      continue;
    }
    ++ends;
    EXPECT_DOUBLE_EQ(q.mass[a], end_mass);
    EXPECT_DOUBLE_EQ(q.density[a], 2411.0);  // never heavier than the mix it sits in, at any r0
    EXPECT_NEAR(q.mass[a] / q.density[a], r0 * r0, 1e-18);  // the particle volume is kept
    for (int k = 0; k < 2; ++k) {
      EXPECT_GE(q.position(k, a), 0.0);
      EXPECT_LE(q.position(k, a), side);
    }
  }
  EXPECT_EQ(ends, 2 * static_cast<int>(q.fibres.size()));
  for (std::size_t f = 0; f < q.fibres.size(); ++f) {
    EXPECT_LE(fibre_length_error(q, Domain<2>{}, q.fibres[f]), 1e-14);
    EXPECT_EQ(q.fibre_id[q.fibres[f].first], static_cast<int>(f));
    EXPECT_EQ(q.fibre_id[q.fibres[f].second], static_cast<int>(f));
  }
  // No end sits on top of another particle: the lattice mismatch is shared by both ends.
  double closest = 1e9;
  for (int a = 0; a < q.fluid_count; ++a)
    for (int b = a + 1; b < q.fluid_count; ++b) closest = std::min(closest, (q.position.col(a) - q.position.col(b)).norm());
  EXPECT_GE(closest, 0.3 * r0);
}

TEST(FibreSeeding, TheSameSeedGivesTheSameFibres) {
  FibreSeeding fibres;
  fibres.count = 50;
  const auto a = block_with_fibres<2>(0.2, 0.005, fibres);
  const auto b = block_with_fibres<2>(0.2, 0.005, fibres);
  fibres.seed = 2;
  const auto c = block_with_fibres<2>(0.2, 0.005, fibres);
  EXPECT_EQ((a.position - b.position).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_GT((a.position - c.position).cwiseAbs().maxCoeff(), 0.0);
}

TEST(FibreSeeding, RefusesMoreFibresThanTheMixHolds) {
  FibreSeeding fibres;
  fibres.count = 5000;
  try {
    block_with_fibres<2>(0.2, 0.005, fibres);
    FAIL() << "no error";
  } catch (const InputError& error) {
    // Named in the seeding input's own terms (io::make_case turns it into the key fibres.count).
    EXPECT_EQ(error.where().part, "fibres") << error.what();
    EXPECT_EQ(error.where().field, "count") << error.what();
    EXPECT_NE(std::string(error.what()).find("fibres need"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace fibresph::geometry
