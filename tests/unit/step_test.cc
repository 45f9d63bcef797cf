// One step of the solver end to end: leapfrog (seed eqs. 15-16, kick then drift), the CSPH
// velocity gradient feeding continuity and Hooke's law, and results independent of the thread
// count.
#include <algorithm>
#include <string>
#include <vector>

#include <Eigen/LU>
#include <gtest/gtest.h>

#include "solver/elasticity.h"
#include "solver/energy_account.h"
#include "solver/kinematics.h"
#include "solver/simulation.h"
#include "solver/simulation_impl.h"
#include "tests/unit/particle_block.h"

namespace slopesph {
namespace {

// A 10 m x 10 m elastic block at 1 m spacing on the rigid base: 100 soil particles.
Scenario small_block() { return testing::elastic_square(10.0); }

TEST(Leapfrog, FirstStepFromRestUnderABodyForce) {
  // Kick then drift: v1 = a0 dt, x1 = x0 + v1 dt. With zero stress at rest a0 = b exactly for the
  // soil beyond the base's reach (2h = 2.4 m above it; lower down the base carries the hydrostatic
  // increment of b and pushes back), so those particles move by b dt^2 (round-off: 1e-15 of it).
  SimulationImpl sim(small_block(), RunOptions{});
  const double dt = sim.stable_step(false), g = 9.80665;
  Forcing gravity;
  gravity.body = Vec2(0.0, -g);
  sim.evaluate(dt, gravity);
  const std::vector<Vec2> start = sim.particles().position;
  sim.step(dt, gravity);
  const Particles& p = sim.particles();
  ASSERT_EQ(p.soil, 100u);
  int checked = 0;
  for (std::size_t i = 0; i < p.soil; ++i) {
    if (start[i].y() < 2.4) continue;
    EXPECT_NEAR(p.velocity[i].y(), -g * dt, 1e-15 * g * dt);
    EXPECT_NEAR(p.displacement[i].y(), -g * dt * dt, 1e-15 * g * dt * dt);
    EXPECT_NEAR(p.displacement[i].x(), 0.0, 1e-15 * g * dt * dt);
    EXPECT_NEAR((p.position[i] - start[i]).y(), p.displacement[i].y(),
                1e-15);  // m, round-off of x ~ 10 m
    ++checked;
  }
  EXPECT_EQ(checked, 80);
  EXPECT_EQ(sim.steps(), 1);
}

TEST(Leapfrog, ModelAtRestWithoutLoadStaysAtRest) {
  SimulationImpl sim(small_block(), RunOptions{});
  const double dt = sim.stable_step(false);
  const Forcing none;
  sim.evaluate(dt, none);
  for (int k = 0; k < 20; ++k) sim.step(dt, none);
  const Particles& p = sim.particles();
  for (std::size_t i = 0; i < p.soil; ++i) {
    EXPECT_EQ(p.velocity[i], Vec2::Zero());
    EXPECT_EQ(p.stress[i].yy, 0.0);
  }
}

// A 20 m x 20 m block at 1 m spacing without viscosity: the stress comes from kinematics only.
Scenario inviscid_block() {
  Scenario s = testing::elastic_square(20.0);
  s.artificial_viscosity.alpha = s.artificial_viscosity.beta = 0.0;
  return s;
}

// The step's own guard (the drift pass, simulation_step.cc): a particle moved through the base
// stops the step that moved it, before its forces, named with that step and time.
TEST(StepGuard, SoilMovedBelowTheBaseStopsThatStep) {
  SimulationImpl sim(small_block(), RunOptions{2});
  const double dt = sim.stable_step(false);
  const Forcing none;
  sim.evaluate(dt, none);
  sim.step(dt, none);
  Particles& p = sim.particles();
  // Particles 3 and 5 of the bottom row put just above the guard's line, dp/2 below the base's
  // top, and moving down at 1 m/s (a P-wave speed would trip the stability guard first): the
  // next drift takes them past it.
  for (std::size_t i : {5u, 3u}) {
    p.position[i].y() = -0.5 + 1e-6;
    p.velocity[i] = {0.0, -1.0};
  }
  try {
    sim.step(dt, none);
    FAIL() << "no ParticleLeftDomain";
  } catch (const ParticleLeftDomain& e) {
    EXPECT_EQ(e.step, 2);
    EXPECT_EQ(e.particle, 3);  // the lowest index outside, whatever the threads
    EXPECT_DOUBLE_EQ(e.time, 2.0 * dt);
    EXPECT_NE(std::string(e.what()).find("below the rigid base at y = 0 m"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(sim.steps(), 1);  // the failing step did not complete
}

TEST(StepKinematics, LinearVelocityFieldDrivesContinuityAndHooke) {
  // v = A x on the soil. Away from the base and the side columns (which hold v_x = 0) every
  // neighbourhood sees the linear field, so after the drift (x' = (I + A dt) x) the CSPH gradient
  // is L = A (I + A dt)^-1 to round-off. Then rho' = rho (1 - tr(L) dt) (continuity) and, from zero
  // stress, sigma = Hooke(sym(L) dt) (the Jaumann term of zero stress vanishes).
  SimulationImpl sim(inviscid_block(), RunOptions{});
  Eigen::Matrix2d A;
  A << 1e-3, 2e-4, -3e-4, -5e-4;  // 1/s
  Particles& p = sim.particles();
  for (std::size_t i = 0; i < p.soil; ++i) p.velocity[i] = A * p.position[i];
  const double dt = sim.stable_step(false);
  const Forcing none;
  sim.evaluate(dt, none);
  const std::vector<Vec2> start = p.position;
  const std::vector<double> density = p.density;
  sim.step(dt, none);

  const Eigen::Matrix2d L = A * (Eigen::Matrix2d::Identity() + A * dt).inverse();
  const ElasticConstants e = elastic_constants(sim.scenario().materials[0]);
  const Stress expected = hooke_increment(e, strain_increment(L, dt));
  const double stress_scale = e.p_wave * A.norm() * dt;  // Pa, ~100
  int checked = 0;
  for (std::size_t i = 0; i < p.soil; ++i) {
    const Vec2& x = start[i];
    if (x.x() < 4.0 || x.x() > 16.0 || x.y() < 4.0) continue;
    // Tolerances: round-off. The CSPH solve carries ~1e-13 relative error in L.
    EXPECT_NEAR(p.density[i], density[i] * (1.0 - L.trace() * dt), 1e-14 * density[i]);
    EXPECT_NEAR(p.stress[i].xx, expected.xx, 1e-10 * stress_scale) << "particle " << i;
    EXPECT_NEAR(p.stress[i].yy, expected.yy, 1e-10 * stress_scale) << "particle " << i;
    EXPECT_NEAR(p.stress[i].zz, expected.zz, 1e-10 * stress_scale) << "particle " << i;
    EXPECT_NEAR(p.stress[i].xy, expected.xy, 1e-10 * stress_scale) << "particle " << i;
    ++checked;
  }
  EXPECT_GT(checked, 150);
}

// Gravity plus a shaking body force with Rayleigh damping, for `steps` steps.
struct Shaken {
  Particles particles;
  Works works;
};

// A shaking run's steps: Rayleigh damping with a stiffness part, the base following Hooke.
Shaken run_shaken(int threads, int steps) {
  Scenario s = small_block();
  s.damping = {0.5, 1e-4};
  SimulationImpl sim(s, RunOptions{threads});
  Forcing forcing;
  forcing.body = Vec2(-2.0, -9.80665);
  forcing.rayleigh = true;
  forcing.elastic_base = true;
  const double dt = sim.stable_step(true);
  sim.evaluate(dt, forcing);
  for (int k = 0; k < steps; ++k) sim.step(dt, forcing);
  return {sim.particles(), sim.works()};
}

TEST(StepThreads, OneAndTwoThreadsGiveBitwiseIdenticalStates) {
  // Every parallel loop writes per particle and reduces only with max, and every work sum runs
  // in particle order: no result may depend on the thread count (exact equality, no tolerance).
  const Shaken first = run_shaken(1, 40), second = run_shaken(2, 40);
  const Particles &one = first.particles, &two = second.particles;
  EXPECT_EQ(one.position, two.position);
  EXPECT_EQ(one.velocity, two.velocity);
  EXPECT_EQ(one.density, two.density);
  for (std::size_t i = 0; i < one.soil; ++i) {
    EXPECT_EQ(one.stress[i].xx, two.stress[i].xx);
    EXPECT_EQ(one.stress[i].yy, two.stress[i].yy);
    EXPECT_EQ(one.stress[i].zz, two.stress[i].zz);
    EXPECT_EQ(one.stress[i].xy, two.stress[i].xy);
  }
  EXPECT_EQ(first.works, second.works);  // the budget's integrals, the damping's among them
  EXPECT_LT(first.works[kDampingWork], 0.0);  // the damping did work (dissipated)
  double moved = 0.0;
  for (const Vec2& u : one.displacement) moved = std::max(moved, u.norm());
  EXPECT_GT(moved, 0.0);  // the run did something
}

}  // namespace
}  // namespace slopesph
