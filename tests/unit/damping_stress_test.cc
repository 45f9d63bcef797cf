// The stiffness-proportional damping stress rides in the momentum columns with the stress,
// T = (sigma + sigma_d) C (forces.h, stress_update.h), and the budget takes its work from its
// power, P = sum_soil V sigma_d : L + sum_base V sigma_d : L (simulation_step.cc, kick_drift.h).
// Check, on an elastic slope with roller walls and the base following Hooke (a shaking step): the
// same step with and without the damping stress gives the same stresses, and the difference of
// the stress parts of the accelerations, a_d = div(sigma_d) / rho, does minus that power,
// sum m v . a_d = -P (the conjugate identity the budget relies on), with P > 0 (dissipative).
#include <algorithm>
#include <cmath>
#include <vector>
#include <random>

#include <gtest/gtest.h>

#include "solver/boundaries.h"
#include "solver/damping.h"
#include "solver/geometry.h"
#include "solver/observer.h"
#include "solver/simulation_impl.h"

namespace slopesph {
namespace {

Scenario elastic_damped_slope() {
  Scenario s;
  s.geometry.slope = {5.0, degrees_to_radians(45.0), 3.0, 3.0, 2.0};
  s.discretization.particle_spacing = 0.5;
  s.materials[0].cohesion_peak = s.materials[0].cohesion_residual = 1e12;  // stays elastic
  // Stiffness part only: a mass part would change the kick, and the two runs would part.
  s.damping = {0.0, 0.01};
  return s;
}

// Random soil velocities (the same for the same seed), the images following.
void shake_up(SimulationImpl& sim) {
  Particles& p = sim.particles();
  std::mt19937 random(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t i = 0; i < p.soil; ++i) p.velocity[i] = {0.3 * u(random), 0.3 * u(random)};
  update_ghosts(p);
}

TEST(DampingStress, RidesInTheStressPartAndDoesMinusItsPower) {
  const Scenario s = elastic_damped_slope();
  SimulationImpl damped(s, {2}), plain(s, {2});
  shake_up(damped);
  shake_up(plain);
  Forcing with;  // a shaking step: Rayleigh on, the base following Hooke
  with.body = Vec2(0.0, -9.81);
  with.rayleigh = true;
  with.elastic_base = true;
  Forcing without = with;
  without.rayleigh = false;
  const double dt = damped.stable_step(true);
  damped.evaluate(dt, with);
  plain.evaluate(dt, without);
  const std::vector<double> density_before = damped.particles().density;
  damped.step(dt, with);
  plain.step(dt, without);

  const Particles &a = damped.particles(), &b = plain.particles();
  const AccelerationParts parts = damped.snapshot().solver.parts;
  ASSERT_EQ(parts.stiffness_power.size(), a.soil);
  double work = 0.0, magnitude = 0.0, power = parts.base_stiffness_power, compression = 0.0;
  for (std::size_t i = 0; i < a.soil; ++i) {
    ASSERT_EQ(a.velocity[i], b.velocity[i]);  // the same kick
    ASSERT_EQ(a.stress[i].xx, b.stress[i].xx);  // the damping stress changes no stress
    const Vec2 damping = a.internal_acceleration[i] - b.internal_acceleration[i];
    const double term = a.mass[i] * a.velocity[i].dot(damping);
    work += term;
    magnitude += std::abs(term);
    // Elastic: V beta_i (D : L) : L >= 0 particle by particle (round-off of a zero rate aside).
    EXPECT_GE(parts.stiffness_power[i], -1e-12 * std::abs(parts.stiffness_power[i]) - 1e-30);
    power += parts.stiffness_power[i];
    compression = std::max(compression, std::abs(a.density[i] / density_before[i] - 1.0));
  }
  EXPECT_GT(power, 0.0);
  EXPECT_GT(parts.base_stiffness_power, 0.0);  // the base's term is there, and dissipates
  EXPECT_GT(magnitude, 0.0);
  // Not to round-off: L takes the volumes m / rho of the gradient pass, the momentum loop those
  // after the step's continuity update, so the two differ by the step's relative density change
  // (largest 8.4e-6 here) and so can the identity: measured 8.0e-7 of P.
  EXPECT_NEAR(work, -power, compression * power) << "work " << work << ", power " << power;
}

TEST(DampingStress, IsOffWithoutStiffnessDamping) {
  Scenario s = elastic_damped_slope();
  s.damping.beta = 0.0;
  SimulationImpl sim(s, {1});
  shake_up(sim);
  Forcing with;
  with.rayleigh = true;
  with.elastic_base = true;
  const double dt = sim.stable_step(true);
  sim.evaluate(dt, with);
  sim.step(dt, with);
  const AccelerationParts parts = sim.snapshot().solver.parts;
  EXPECT_TRUE(parts.stiffness_power.empty());
  EXPECT_EQ(parts.base_stiffness_power, 0.0);
}

// A compliant base (compliant_base.h) takes its pair forces from the stresses alone: with the
// damping stress in them, its massless columns' velocity (force over impedance) fed beta D : L back
// into their force with a gain no step lowers, and a seed-soil layer on a half-space of the same
// soil blew up in its first shaking step (particle speed past the P-wave speed). 2 m spacing, 20 m
// x 10 m, 0.5 s of gravity loading, 0.3 s of 600 gal at 1.2 Hz, Rayleigh 5 % at 1 and 10 Hz.
TEST(DampingStress, ACompliantBaseStaysStableUnderIt) {
  Scenario s;
  s.geometry.type = Geometry::Type::polygon;
  s.geometry.vertices = {{0, 0}, {20, 0}, {20, 10}, {0, 10}};
  s.discretization.particle_spacing = 2.0;
  s.materials[0].cohesion_peak = s.materials[0].cohesion_residual = 1e12;  // stays elastic
  s.base.type = BaseBoundary::Type::compliant;  // the half-space of the soil above
  s.gravity_loading.duration = 0.5;
  s.ground_motion.duration = 0.3;
  s.ground_motion.ramp = 0.1;
  s.output.frame_interval = 1e3;
  s.damping = rayleigh_from_ratio(0.05, 1.0, 10.0);
  SimulationImpl sim(s, {2});
  Observer quiet;
  Summary summary;
  ASSERT_NO_THROW(summary = sim.run(quiet, CancelToken{}));
  EXPECT_LT(summary.max_displacement, 0.1);  // m: an elastic layer shaken for 0.3 s
}

}  // namespace
}  // namespace slopesph
