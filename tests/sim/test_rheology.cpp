// Effective viscosity of the regularised laws (paper eq. 1 and 4).
#include <gtest/gtest.h>

#include <cmath>

#include "sim/rheology.hpp"

namespace fibresph {
namespace {

TEST(Rheology, BinghamLimits) {
  Rheology law{RheologyModel::bingham, 70.0, 200.0, 1e5, 1.0, 0.0};
  EXPECT_DOUBLE_EQ(law.effective_viscosity(0.0), 70.0 + 1e5 * 200.0);  // eta + m tau0
  EXPECT_NEAR(law.effective_viscosity(1e-14), 70.0 + 1e5 * 200.0, 1e-8 * 2e7);
  EXPECT_NEAR(law.effective_viscosity(10.0), 70.0 + 200.0 / 10.0, 1e-9);
  // tau = eta gd + tau0 (1 - exp(-m gd))
  for (double gd : {1e-7, 1e-5, 1e-3, 0.1, 5.0})
    EXPECT_NEAR(law.shear_stress(gd), 70.0 * gd + 200.0 * (1.0 - std::exp(-1e5 * gd)), 1e-9 * (1 + law.shear_stress(gd)));
  EXPECT_DOUBLE_EQ(law.max_viscosity(), 70.0 + 2e7);
  EXPECT_TRUE(law.unyielded(1e-6));
  EXPECT_FALSE(law.unyielded(1.0));
}

TEST(Rheology, NewtonianAndCap) {
  Rheology water{RheologyModel::newtonian, 1e-3, 0.0, 1e4, 1.0, 0.0};
  EXPECT_DOUBLE_EQ(water.effective_viscosity(0.0), 1e-3);
  EXPECT_DOUBLE_EQ(water.effective_viscosity(123.0), 1e-3);
  Rheology capped{RheologyModel::bingham, 70.0, 200.0, 1e7, 1.0, 1e5};
  EXPECT_DOUBLE_EQ(capped.effective_viscosity(0.0), 1e5);
}

TEST(Rheology, HerschelBulkley) {
  Rheology hb{RheologyModel::herschel_bulkley, 10.0, 50.0, 1e4, 0.5, 0.0};
  const double gd = 4.0;
  EXPECT_NEAR(hb.effective_viscosity(gd), 10.0 * std::pow(gd, -0.5) + 50.0 * (1 - std::exp(-1e4 * gd)) / gd, 1e-12);
  EXPECT_TRUE(std::isfinite(hb.effective_viscosity(0.0)));
}

}  // namespace
}  // namespace fibresph
