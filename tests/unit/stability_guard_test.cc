// The guard that stops a diverging run with the step, time and particle (issue 2, Part 1 item 8).
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "solver/elasticity.h"
#include "solver/simulation_impl.h"
#include "tests/unit/particle_block.h"

namespace slopesph {
namespace {

// A 10 m x 10 m elastic block at 1 m spacing on the rigid base: 100 soil particles.
Scenario small_block() { return testing::elastic_square(10.0); }

TEST(StabilityGuard, SpeedAboveThePWaveSpeedStopsTheRun) {
  SimulationImpl sim(small_block(), RunOptions{});
  const double dt = sim.stable_step(false);
  const Forcing none;
  sim.evaluate(dt, none);
  // An acceleration that takes particle 5 past Vp within one step.
  const double vp = p_wave_speed(sim.scenario().materials[0]);
  sim.particles().acceleration[5] = Vec2(2.0 * vp / dt, 0.0);
  try {
    sim.step(dt, none);
    FAIL() << "no NumericalInstability";
  } catch (const NumericalInstability& e) {
    EXPECT_EQ(e.particle, 5);
    EXPECT_EQ(e.step, 1);
    EXPECT_NEAR(e.time, dt, 1e-15);
    EXPECT_NE(std::string(e.what()).find("particle 5"), std::string::npos);
  }
}

TEST(StabilityGuard, NonFiniteVelocityStopsTheRun) {
  // A NaN velocity makes the pair gradients of the particle NaN, hence the accelerations around
  // it: the guard stops the run at the end of the step.
  SimulationImpl sim(small_block(), RunOptions{});
  const double dt = sim.stable_step(false);
  const Forcing none;
  sim.evaluate(dt, none);
  sim.particles().velocity[7].x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(sim.step(dt, none), NumericalInstability);
}

// A runaway but finite acceleration (here 1e200 m/s^2) must stop the run before the next drift:
// otherwise the step drifts the particle ~1e192 m away and the neighbour search sizes its cell
// grid from it (std::length_error, or out of memory for smaller runaways).
TEST(StabilityGuard, RunawayFiniteAccelerationStopsTheRun) {
  SimulationImpl sim(small_block(), RunOptions{});
  const double dt = sim.stable_step(false);
  const Forcing none;
  sim.evaluate(dt, none);
  sim.particles().acceleration[5] = Vec2(1e200, 0.0);
  EXPECT_THROW(sim.step(dt, none), NumericalInstability);
}

}  // namespace
}  // namespace slopesph
