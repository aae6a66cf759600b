// The speeds the time step takes (sim/flow_speeds.hpp), on hand-placed particles, r0 = 1, support
// 2.6, rho = 1000: the CFL speed relative to the neighbours (to a wall, along its normal) and a
// particle's own up to the viscous speed mu / (rho r0), or each particle's own, neither counting
// spray; the fastest speed of any particle for the reach bound.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/flow_speeds.hpp"

namespace fibresph {
namespace {

// 0 and 1: interior, side by side above a wall particle (2, the wall surface below them, normal
// +y); 3: a lone surface particle far off (spray).
struct SheetOnAWall {
  ParticleSet<2> particles;
  NeighbourList<2> neighbours;
  SimulationSettings<2> settings;
  Domain<2> domain;
  SheetOnAWall(const Vec<2>& u0, const Vec<2>& u1, const Vec<2>& wall_velocity, double mu = 0.0) {
    particles.position.resize(2, 4);
    particles.position << 0.0, 1.0, 0.0, 20.0,
                          5.0, 5.0, 4.0, 5.0;
    particles.velocity.setZero(2, 4);
    particles.velocity.col(0) = u0;
    particles.velocity.col(1) = u1;
    particles.velocity.col(3) = Vec<2>(0.0, 40.0);
    particles.kind = {ParticleKind::fluid, ParticleKind::fluid, ParticleKind::wall, ParticleKind::fluid};
    // Fluid first: swap the wall particle to the end.
    particles.position.col(2).swap(particles.position.col(3));
    particles.velocity.col(2).swap(particles.velocity.col(3));
    std::swap(particles.kind[2], particles.kind[3]);
    particles.fluid_count = 3;
    particles.density = Eigen::VectorXd::Constant(4, 1000.0);
    particles.effective_viscosity = Eigen::VectorXd::Constant(3, mu);
    settings.r0 = 1.0;
    particles.free_surface = {interior_particle, interior_particle, open_surface};
    particles.wall_normal = VecArray<2>(2, 1);
    particles.wall_normal.col(0) = Vec<2>(0.0, 1.0);
    particles.wall_depth = Eigen::VectorXd::Zero(1);
    particles.wall_index = {0};
    settings.walls.resize(1);
    settings.walls[0].velocity = wall_velocity;
    domain.lower = Vec<2>(-10.0, -10.0);
    domain.upper = Vec<2>(40.0, 10.0);
    neighbours.build(particles, domain, Kernel<2>(KernelType::wendland_c2, 1.3));
  }
};

TEST(FlowSpeeds, TheRelativeSpeedIsToTheNeighboursAndAlongAWallsNormal) {
  // 0 and 1 move together at 10 m/s along the wall and close on it at 3 m/s: the pair's relative
  // speed is 0, so the wall's normal part binds; the spray's 40 m/s counts only as the fastest.
  SheetOnAWall sheet(Vec<2>(10.0, -3.0), Vec<2>(10.0, -3.0), Vec<2>::Zero());
  FlowSpeeds speeds = flow_speeds(sheet.particles, sheet.neighbours, sheet.settings);
  EXPECT_DOUBLE_EQ(speeds.cfl, 3.0);
  EXPECT_DOUBLE_EQ(speeds.fastest, 40.0);
  // Inviscid (mu = 0): a wall sliding along itself (a belt) changes nothing, only the normal part
  // counts.
  SheetOnAWall belt(Vec<2>(10.0, -3.0), Vec<2>(10.0, -3.0), Vec<2>(5.0, 0.0));
  EXPECT_DOUBLE_EQ(flow_speeds(belt.particles, belt.neighbours, belt.settings).cfl, 3.0);
  // Moving apart along the wall at 4 m/s relative to each other: the pair binds.
  SheetOnAWall shear(Vec<2>(10.0, -3.0), Vec<2>(14.0, -3.0), Vec<2>::Zero());
  EXPECT_DOUBLE_EQ(flow_speeds(shear.particles, shear.neighbours, shear.settings).cfl, 4.0);
}

TEST(FlowSpeeds, AParticlesOwnSpeedCountsUpToTheViscousSpeed) {
  // mu / (rho r0) = 2 m/s: of the pair's own 10.4 m/s, 2 count, less than the 3 closing on the wall.
  SheetOnAWall paste(Vec<2>(10.0, -3.0), Vec<2>(10.0, -3.0), Vec<2>::Zero(), 2000.0);
  EXPECT_DOUBLE_EQ(flow_speeds(paste.particles, paste.neighbours, paste.settings).cfl, 3.0);
  // mu / (rho r0) = 5 m/s: 5 count, more than the 3.
  SheetOnAWall thicker(Vec<2>(10.0, -3.0), Vec<2>(10.0, -3.0), Vec<2>::Zero(), 5000.0);
  EXPECT_DOUBLE_EQ(flow_speeds(thicker.particles, thicker.neighbours, thicker.settings).cfl, 5.0);
  // mu / (rho r0) = 100 m/s: all of it, the paper's bound.
  SheetOnAWall stiff(Vec<2>(10.0, -3.0), Vec<2>(10.0, -3.0), Vec<2>::Zero(), 1e5);
  EXPECT_DOUBLE_EQ(flow_speeds(stiff.particles, stiff.neighbours, stiff.settings).cfl, std::hypot(10.0, 3.0));
}

TEST(FlowSpeeds, TheAbsoluteSpeedIsThePapersVmaxWithoutTheSpray) {
  SheetOnAWall sheet(Vec<2>(10.0, -3.0), Vec<2>(14.0, -3.0), Vec<2>::Zero());
  sheet.settings.cfl_speed = CflSpeed::absolute;
  const FlowSpeeds speeds = flow_speeds(sheet.particles, sheet.neighbours, sheet.settings);
  EXPECT_DOUBLE_EQ(speeds.cfl, std::hypot(14.0, 3.0));
  EXPECT_DOUBLE_EQ(speeds.fastest, 40.0);
}

TEST(FlowSpeeds, ABodyMovingAsOneHasNoCflSpeed) {
  // The pair in rigid translation, the wall particle moved out of its support: only the reach
  // bound is left.
  SheetOnAWall sheet(Vec<2>(10.0, -3.0), Vec<2>(10.0, -3.0), Vec<2>::Zero());
  sheet.particles.position.col(3) = Vec<2>(30.0, -5.0);
  sheet.neighbours.build(sheet.particles, sheet.domain, Kernel<2>(KernelType::wendland_c2, 1.3));
  const FlowSpeeds speeds = flow_speeds(sheet.particles, sheet.neighbours, sheet.settings);
  EXPECT_DOUBLE_EQ(speeds.cfl, 0.0);
  EXPECT_DOUBLE_EQ(speeds.fastest, 40.0);
}

}  // namespace
}  // namespace fibresph
