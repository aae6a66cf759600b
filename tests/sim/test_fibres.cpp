// The fibre constraint on its own, in prescribed velocity fields (VALIDATION.md section 5): a
// rigid pair advected by simple shear turns as Jeffery's equation with lambda = 1,
// cot phi = cot phi0 + gd t; a fibre along the flow or the vorticity axis stays put; planar
// extension turns it onto the stretching axis; the projection conserves momentum exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

#include <Eigen/Geometry>

#include "sim/fibres.hpp"

namespace fibresph {
namespace {

constexpr double pi = 3.14159265358979323846;

// These fields need no box: a non-periodic domain (the default) leaves displacements alone.
template <int D>
Domain<D> domain_of(const ParticleSet<D>&) {
  return Domain<D>{};
}

template <int D>
ParticleSet<D> one_fibre(const Vec<D>& centre, const Vec<D>& direction, double length, double m1, double m2) {
  ParticleSet<D> q;
  q.position.resize(D, 2);
  q.position.col(0) = centre - 0.5 * length * direction;
  q.position.col(1) = centre + 0.5 * length * direction;
  q.velocity = VecArray<D>::Zero(D, 2);
  q.mass.resize(2);
  q.mass << m1, m2;
  q.density = Eigen::VectorXd::Constant(2, 2400.0);
  q.pressure = Eigen::VectorXd::Zero(2);
  q.kind.assign(2, ParticleKind::fibre);
  q.fluid_count = 2;
  q.fibres = {FibrePair{0, 1, length}};
  q.finalise();
  return q;
}

// Advects the ends through a steady field with the midpoint rule and holds the length by
// projection after every step, as the stepper does after its position update.
template <int D>
void advect(ParticleSet<D>& q, const std::function<Vec<D>(const Vec<D>&)>& field, double dt, int steps) {
  for (int s = 0; s < steps; ++s) {
    for (int a = 0; a < q.fluid_count; ++a) {
      const Vec<D> x = q.position.col(a);
      const Vec<D> middle = x + 0.5 * dt * field(x);
      q.velocity.col(a) = field(middle);
      q.position.col(a) = x + dt * q.velocity.col(a);
    }
    project_fibres(q, Domain<D>{});
  }
}

double in_plane_angle(const Vec<2>& e) { return std::atan2(e.y(), e.x()); }

TEST(FibreInSimpleShear, FollowsJefferyWithinHalfADegree) {
  constexpr double shear = 4.0, length = 0.03, dt = 0.005 / shear;
  const auto field = [](const Vec<2>& x) { return Vec<2>(shear * x.y(), 0.0); };
  for (double phi0_degrees : {30.0, 90.0, 135.0}) {
    const double phi0 = phi0_degrees * pi / 180.0;
    auto q = one_fibre<2>(Vec<2>(0.1, 0.02), Vec<2>(std::cos(phi0), std::sin(phi0)), length, 1.0, 3.0);
    double worst = 0.0, worst_length = 0.0;
    for (int k = 1; k <= 200; ++k) {  // to gd t = 20
      advect<2>(q, field, dt, 20);
      const double t = k * 20 * dt;
      double phi = in_plane_angle(fibre_direction(q, domain_of(q), q.fibres[0]));
      if (phi < 0.0) phi += pi;  // a fibre has no head: its angle lives in [0, pi)
      const double jeffery = std::atan2(1.0, shear * t + std::cos(phi0) / std::sin(phi0));
      worst = std::max(worst, std::abs(phi - jeffery) * 180.0 / pi);
      worst_length = std::max(worst_length, fibre_length_error(q, domain_of(q), q.fibres[0]));
    }
    RecordProperty("worst_angle_error_degrees_phi0_" + std::to_string(static_cast<int>(phi0_degrees)),
                   std::to_string(worst));
    EXPECT_LE(worst, 0.5) << "phi0 = " << phi0_degrees;
    EXPECT_LE(worst_length, 1e-12);
  }
}

TEST(FibreInSimpleShear, AlongTheFlowStaysPut) {
  const auto field = [](const Vec<2>& x) { return Vec<2>(4.0 * x.y(), 0.0); };
  auto q = one_fibre<2>(Vec<2>(0.0, 0.05), Vec<2>(1.0, 0.0), 0.03, 1.0, 1.0);
  advect<2>(q, field, 1e-3, 5000);
  EXPECT_NEAR(in_plane_angle(fibre_direction(q, domain_of(q), q.fibres[0])), 0.0, 1e-12);
}

TEST(FibreInSimpleShear, AlongTheVorticityAxisStaysPut) {
  const auto field = [](const Vec<3>& x) { return Vec<3>(4.0 * x.y(), 0.0, 0.0); };
  auto q = one_fibre<3>(Vec<3>(0.0, 0.05, 0.0), Vec<3>(0.0, 0.0, 1.0), 0.03, 1.0, 2.0);
  advect<3>(q, field, 1e-3, 5000);
  EXPECT_NEAR(fibre_direction(q, domain_of(q), q.fibres[0]).z(), 1.0, 1e-12);
}

TEST(FibreInPlanarExtension, TurnsOntoTheStretchingAxis) {
  // u = (e x, -e y): tan phi = tan phi0 exp(-2 e t).
  constexpr double rate = 2.0, dt = 1e-3, phi0 = 1.2;
  const auto field = [](const Vec<2>& x) { return Vec<2>(rate * x.x(), -rate * x.y()); };
  auto q = one_fibre<2>(Vec<2>(0.01, 0.01), Vec<2>(std::cos(phi0), std::sin(phi0)), 0.03, 1.0, 1.0);
  advect<2>(q, field, dt, 1500);
  const double expected = std::atan(std::tan(phi0) * std::exp(-2.0 * rate * 1.5));
  EXPECT_NEAR(in_plane_angle(fibre_direction(q, domain_of(q), q.fibres[0])), expected, 1e-4);
  EXPECT_LT(in_plane_angle(fibre_direction(q, domain_of(q), q.fibres[0])), 0.01);
}

TEST(FibreProjection, ConservesMomentumAndAngularMomentum) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  constexpr int fibres = 50;
  ParticleSet<3> q;
  q.position.resize(3, 2 * fibres);
  q.velocity.resize(3, 2 * fibres);
  q.mass.resize(2 * fibres);
  for (int f = 0; f < fibres; ++f) {
    const Vec<3> centre(uniform(random), uniform(random), uniform(random));
    const Vec<3> e = Vec<3>(uniform(random), uniform(random), uniform(random)).normalized();
    const double stretch = 1.0 + 0.05 * uniform(random);  // lengths off by up to 5 %
    q.position.col(2 * f) = centre - 0.015 * stretch * e;
    q.position.col(2 * f + 1) = centre + 0.015 * stretch * e;
    for (int k = 0; k < 2; ++k) {
      q.velocity.col(2 * f + k) = Vec<3>(uniform(random), uniform(random), uniform(random));
      q.mass[2 * f + k] = 1.0 + uniform(random) * 0.5;
    }
    q.fibres.push_back(FibrePair{2 * f, 2 * f + 1, 0.03});
  }
  q.density = Eigen::VectorXd::Constant(2 * fibres, 2400.0);
  q.pressure = Eigen::VectorXd::Zero(2 * fibres);
  q.kind.assign(2 * fibres, ParticleKind::fibre);
  q.fluid_count = 2 * fibres;
  q.finalise();
  auto momentum = [&] {
    Vec<3> p = Vec<3>::Zero(), l = Vec<3>::Zero(), centre = Vec<3>::Zero();
    for (int a = 0; a < q.fluid_count; ++a) {
      p += q.mass[a] * q.velocity.col(a);
      l += q.mass[a] * Vec<3>(q.position.col(a)).cross(Vec<3>(q.velocity.col(a)));
      centre += q.mass[a] * q.position.col(a);
    }
    return std::array<Vec<3>, 3>{p, l, centre};
  };
  const auto before = momentum();
  const VecArray<3> velocity = q.velocity;
  project_fibres(q, Domain<3>{});
  const auto after = momentum();
  EXPECT_LE((after[0] - before[0]).norm(), 1e-13 * (1.0 + before[0].norm())) << "linear momentum";
  EXPECT_LE((after[2] - before[2]).norm(), 1e-13 * (1.0 + before[2].norm())) << "centre of mass";
  // No torque: the impulses act along the fibres, so about any point they add no angular momentum.
  Vec<3> torque = Vec<3>::Zero();
  for (int a = 0; a < q.fluid_count; ++a)
    torque += q.mass[a] * Vec<3>(q.position.col(a) + Vec<3>(0.3, -0.2, 0.5)).cross(Vec<3>(q.velocity.col(a) - velocity.col(a)));
  EXPECT_LE(torque.norm(), 1e-13);
  EXPECT_LE(max_fibre_length_error(q, Domain<3>{}), 1e-14);
  // And nothing stretches any more: the relative velocity of the ends is normal to the fibre.
  for (const auto& fibre : q.fibres)
    EXPECT_NEAR((q.velocity.col(fibre.second) - q.velocity.col(fibre.first)).dot(fibre_direction(q, domain_of(q), fibre)), 0.0, 1e-13);
}

TEST(FibrePenalty, ForcesAreEqualOppositeAndAlongTheFibre) {
  auto q = one_fibre<2>(Vec<2>(0.0, 0.0), Vec<2>(0.6, 0.8), 0.0301, 1.0, 2.0);
  q.fibres[0].length = 0.03;
  std::vector<PenaltyIterate<2>> iterates;
  start_penalty(q, Domain<2>{}, iterates);
  EXPECT_EQ(update_penalty_forces(q, Domain<2>{}, iterates, 1e-5, 1e-3), 1);
  const Vec<2> f0 = q.fibre_force.col(0), f1 = q.fibre_force.col(1);
  EXPECT_NEAR((f0 + f1).norm(), 0.0, 1e-12);
  EXPECT_NEAR(std::abs(f1.normalized().dot(Vec<2>(0.6, 0.8))), 1.0, 1e-12);
  EXPECT_LT(f1.dot(Vec<2>(0.6, 0.8)), 0.0);  // too long: the ends are pulled together
  // Within the tolerance: no force.
  q.fibre_force.setZero();
  q.fibres[0].length = 0.0301 * (1.0 + 5e-6);
  start_penalty(q, Domain<2>{}, iterates);
  EXPECT_EQ(update_penalty_forces(q, Domain<2>{}, iterates, 1e-5, 1e-3), 0);
}

}  // namespace
}  // namespace fibresph
