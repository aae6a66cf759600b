// The pressure projection (sim/pressure.hpp, paper eqs. 9-10) on a hand-placed block with a
// manufactured solution: u* = (dt / rho) grad p_exact is a pure gradient field, so the PPE must
// give back p_exact and the corrector must take u* to rest. p_exact = sin(pi x / L) sin(pi y / L)
// vanishes on the block's outer ring of particles, which is marked free surface (p = 0 there, the
// Dirichlet condition). The error is the operators' discretisation error, second order in r0.
// And the floor's Neumann ghost: a layer at rest gets the hydrostatic pressure. And the registry of
// pressure schemes.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/kinematics.hpp"
#include "sim/pressure.hpp"
#include "sim/pressure_scheme.hpp"
#include "sim/walls.hpp"
#include "support/hand_made_particles.hpp"

namespace fibresph {
namespace {

constexpr double rho = 1000.0, side_length = 0.2, amplitude = 1000.0, dt = 1e-3;
const double pi = std::acos(-1.0);

struct Errors {
  double pressure = 0.0;  // largest |p - p_exact| / amplitude, interior particles
  double speed = 0.0;     // largest |u| after the corrector over the largest |u*|
};

Errors project_a_gradient_field(int across, const std::string& gradient) {
  const double r0 = side_length / (across - 1);
  SimulationSettings<2> settings;
  settings.r0 = r0;
  settings.density = rho;
  settings.domain.lower = Vec<2>(-0.5, -0.5);
  settings.domain.upper = Vec<2>(0.7, 0.7);
  settings.pressure_solver = {"cg_ichol", 1e-12, 5000};
  settings.pressure_gradient = pressure_gradient_from_name(gradient);
  std::vector<Vec<2>> mix;
  for (int i = 0; i < across; ++i)
    for (int j = 0; j < across; ++j) mix.push_back(Vec<2>(i * r0, j * r0));
  ParticleSet<2> q = testing::hand_made_particles<2>(mix, ParticleKind::fluid, {}, {}, 0.5 * r0, rho * r0 * r0);
  q.density.setConstant(rho);
  q.finalise();
  auto exact = [&](const Vec<2>& x) { return amplitude * std::sin(pi * x[0] / side_length) * std::sin(pi * x[1] / side_length); };
  auto exact_gradient = [&](const Vec<2>& x) {
    const double k = pi / side_length;
    return Vec<2>(amplitude * k * std::cos(k * x[0]) * std::sin(k * x[1]), amplitude * k * std::sin(k * x[0]) * std::cos(k * x[1]));
  };
  VecArray<2> u_star(2, q.size());
  u_star.setZero();
  for (int a = 0; a < q.fluid_count; ++a) {
    const Vec<2> x = q.position.col(a);
    const bool ring = x[0] < 0.5 * r0 || x[1] < 0.5 * r0 || x[0] > side_length - 0.5 * r0 || x[1] > side_length - 0.5 * r0;
    q.free_surface[a] = ring ? open_surface : interior_particle;
    u_star.col(a) = dt / rho * exact_gradient(x);
  }
  NeighbourList<2> neighbours;
  neighbours.build(q, settings.domain, Kernel<2>(settings.kernel, settings.h()));
  const Eigen::VectorXd volume = q.mass.cwiseQuotient(q.density);
  KernelCorrection<2> correction;
  correction.compute(neighbours, volume, true);
  const std::vector<WallSettings<2>> walls;
  const WallModel<2> model(q, walls, r0);
  PressureProjection<2> projection(settings);
  projection.use_symmetric_gradient(gradient == "symmetric");
  const StepContext<2> step{q, neighbours, correction, model, volume, dt};
  const PressureReport report = projection.solve(step, u_star, false);
  EXPECT_TRUE(report.converged);
  EXPECT_EQ(report.unknowns, (across - 2) * (across - 2));
  projection.correct(step, u_star);
  Errors e;
  double largest = 0.0;
  for (int a = 0; a < q.fluid_count; ++a) {
    largest = std::max(largest, u_star.col(a).norm());
    if (q.free_surface[a]) continue;
    e.pressure = std::max(e.pressure, std::abs(q.pressure[a] - exact(q.position.col(a))) / amplitude);
  }
  for (int a = 0; a < q.fluid_count; ++a) {
    const Vec<2> x = q.position.col(a);
    const double margin = 2.0 * settings.h();  // the corrector's gradient needs a full support
    if (x[0] < margin || x[1] < margin || x[0] > side_length - margin || x[1] > side_length - margin) continue;
    e.speed = std::max(e.speed, q.velocity.col(a).norm() / largest);
  }
  return e;
}

TEST(PressureProjection, GivesBackThePotentialOfAGradientFieldAtSecondOrder) {
  const Errors coarse = project_a_gradient_field(21, "corrected"), fine = project_a_gradient_field(41, "corrected");
  std::printf("pressure error %.3e -> %.3e (order %.2f); speed left %.3e -> %.3e\n", coarse.pressure, fine.pressure,
              std::log2(coarse.pressure / fine.pressure), coarse.speed, fine.speed);
  // Measured: 5.3e-3 -> 1.4e-3 of the amplitude (order 1.94), and 1.6e-2 -> 4.3e-3 of |u*| left
  // (order 1.87), 21 and 41 particles across.
  EXPECT_LT(coarse.pressure, 0.01);
  EXPECT_GT(std::log2(coarse.pressure / fine.pressure), 1.7);
  EXPECT_LT(fine.speed, 0.01);
  EXPECT_GT(std::log2(coarse.speed / fine.speed), 1.5);
}

// A periodic layer at rest on a no-slip floor (three wall rows): after a step of free fall,
// u* = u + dt g, the PPE with the floor's Neumann ghosts gives the hydrostatic pressure
// rho g (y_top - y) under the free-surface row (p = 0), and the corrector brings the layer back to
// rest. This is the floor's ghost pressure, dp/dn = rho / dt (u*_a - u_w).n, in the solve.
TEST(PressureProjection, ALayerOnAFloorGetsTheHydrostaticPressureAndStaysAtRest) {
  const double r0 = 0.01, g = 9.81, dt = 1e-3;
  const int across = 20, rows = 15;
  SimulationSettings<2> settings;
  settings.r0 = r0;
  settings.density = rho;
  settings.gravity = Vec<2>(0.0, -g);
  settings.domain.lower = Vec<2>(0.0, -0.1);
  settings.domain.upper = Vec<2>(across * r0, 0.5);
  settings.domain.periodic = {true, false};
  settings.pressure_solver = {"cg_ichol", 1e-12, 5000};
  settings.pressure_gradient = PressureGradient::corrected;
  std::vector<Vec<2>> mix, wall, normals;
  for (int i = 0; i < across; ++i) {
    for (int j = 0; j < rows; ++j) mix.push_back(Vec<2>((i + 0.5) * r0, (j + 0.5) * r0));
    for (int k = 0; k < 3; ++k) {
      wall.push_back(Vec<2>((i + 0.5) * r0, -(k + 0.5) * r0));
      normals.push_back(Vec<2>(0.0, 1.0));
    }
  }
  ParticleSet<2> q = testing::hand_made_particles<2>(mix, ParticleKind::fluid, wall, normals, 0.5 * r0, rho * r0 * r0);
  for (int k = 0; k < q.size() - q.fluid_count; ++k) q.wall_depth[k] = (k % 3 + 0.5) * r0;
  q.density.setConstant(rho);
  q.finalise();
  const double top = (rows - 0.5) * r0;
  VecArray<2> u_star = VecArray<2>::Zero(2, q.size());
  for (int a = 0; a < q.fluid_count; ++a) {
    q.free_surface[a] = q.position(1, a) > top - 0.5 * r0 ? open_surface : interior_particle;
    u_star.col(a) = dt * settings.gravity;
  }
  NeighbourList<2> neighbours;
  neighbours.build(q, settings.domain, Kernel<2>(settings.kernel, settings.h()));
  const Eigen::VectorXd volume = q.mass.cwiseQuotient(q.density);
  KernelCorrection<2> correction;
  correction.compute(neighbours, volume, true);
  const std::vector<WallSettings<2>> walls{WallSettings<2>{}};
  const WallModel<2> model(q, walls, r0);
  PressureProjection<2> projection(settings);
  projection.use_symmetric_gradient(false);
  const StepContext<2> step{q, neighbours, correction, model, volume, dt};
  ASSERT_TRUE(projection.solve(step, u_star, false).converged);
  projection.correct(step, u_star);
  double pressure_error = 0.0, speed = 0.0;
  for (int a = 0; a < q.fluid_count; ++a) {
    pressure_error = std::max(pressure_error, std::abs(q.pressure[a] - rho * g * (top - q.position(1, a))));
    speed = std::max(speed, q.velocity.col(a).norm());
  }
  std::printf("hydrostatic pressure error %.3e of rho g H, speed left %.3e of g dt\n", pressure_error / (rho * g * top),
              speed / (g * dt));
  // Linear pressure, so exact but for the solver's tolerance (measured 8.9e-9 and 1.2e-7).
  EXPECT_LT(pressure_error, 1e-6 * rho * g * top);
  EXPECT_LT(speed, 1e-5 * g * dt);
}

}  // namespace
}  // namespace fibresph

namespace fibresph {
namespace {

// pressure.scheme names a registered scheme (sim/pressure_schemes.cpp), the paper's first; what
// each does in a step is its entry's.
TEST(PressureSchemes, AreRegisteredByNameWithWhatTheyDoInAStep) {
  EXPECT_EQ(pressure_scheme_names(), (std::vector<std::string>{"plain", "carried", "incremental"}));
  const auto plain = pressure_scheme_steps("plain"), carried = pressure_scheme_steps("carried"),
             incremental = pressure_scheme_steps("incremental");
  EXPECT_FALSE(plain.carries_pressure);
  EXPECT_FALSE(plain.solves_increment);
  EXPECT_TRUE(carried.carries_pressure);
  EXPECT_FALSE(carried.solves_increment);
  EXPECT_TRUE(incremental.carries_pressure);
  EXPECT_TRUE(incremental.solves_increment);
  EXPECT_THROW(pressure_scheme_steps("lagged"), std::invalid_argument);
  for (const auto& scheme : pressure_schemes()) EXPECT_FALSE(scheme.doc.empty()) << scheme.name;
}

}  // namespace
}  // namespace fibresph
