// The highest frequency of the elastic operator (solver/highest_frequency.h) and the damped step
// limit built on it (solver/damping.h; sph-solids.md: dt <= (2 / w)(sqrt(1 + xi^2) - xi)).
#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "solver/damping.h"
#include "solver/highest_frequency.h"
#include "solver/simulation_impl.h"
#include "tests/unit/particle_block.h"

namespace slopesph {
namespace {

constexpr double kBeta = 0.01;  // s: strong stiffness damping, so that the damped limit binds

// The 10 m elastic square at 1 m spacing on the base, with stiffness-proportional damping.
Scenario damped_square() {
  Scenario s = testing::elastic_square(10.0);
  s.damping = {0.0, kBeta};
  return s;
}

FrequencyEstimate estimate(const Scenario& s, int iterations, int threads,
                           const std::vector<Vec2>& start = {},
                           FrequencyOperator kind = FrequencyOperator::elastic) {
  SimulationImpl sim(s, RunOptions{threads});
  PairCache cache;
  return highest_elastic_frequency(s, sim.particles(), sim.neighbours(), cache, start, iterations,
                                   threads, kind);
}

// The limit of dt^2 w_e^2 + 2 dt beta w_d^2 <= 4 (damping.h), without the solver's 0.8 margin.
double damped_limit(double w_elastic, double w_damping) {
  const double c = kBeta * w_damping * w_damping;
  return 4.0 / (c + std::sqrt(c * c + 4.0 * w_elastic * w_elastic));
}

TEST(HighestFrequency, ConvergesToAModeBelowTheLatticeBound) {
  const Scenario s = damped_square();
  const FrequencyEstimate e = estimate(s, 300, 1);
  // An eigenvector: K u = -w^2 u to 1e-3 (measured 1e-4 after 300 iterations; 150 give 1e-3).
  EXPECT_LT(e.residual, 1e-3);
  // 2 Vp / dp bounds the 3-point lattice; the SPH operator, two kernel-wide first derivatives,
  // carries less: 0.54 of it here (0.446 for the bulk P-wave of an infinite lattice at
  // h = 1.2 dp, the rest from the free surface's corners). Bracket, not a fit.
  const double bound = max_lattice_frequency(s);
  EXPECT_GT(e.omega, 0.4 * bound);
  EXPECT_LT(e.omega, bound);
}

TEST(HighestFrequency, LeavesTheParticlesAsItFoundThem) {
  // It borrows the velocities and stresses as scratch: a run must go on bitwise as without it.
  const Scenario s = damped_square();
  SimulationImpl sim(s, RunOptions{});
  Particles& p = sim.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.velocity[i] = Vec2(1e-3 * static_cast<double>(i % 7), -2e-3);
    p.stress[i] = {-1e5, -2e5, -1.5e5, 1e4 * static_cast<double>(i % 3)};
    p.artificial_stress[i] = {1e-3, 0.0, 0.0, 0.0};
  }
  const Particles before = p;
  PairCache cache;
  highest_elastic_frequency(s, p, sim.neighbours(), cache, {}, 20, 1);
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ(p.velocity[i], before.velocity[i]) << i;
    EXPECT_EQ(p.stress[i].xy, before.stress[i].xy) << i;
    EXPECT_EQ(p.stress[i].zz, before.stress[i].zz) << i;
    EXPECT_EQ(p.artificial_stress[i].xx, before.artificial_stress[i].xx) << i;
  }
}

TEST(HighestFrequency, SetsTheDampedStepOfTheSimulationOnlyWithStiffnessDamping) {
  const Scenario s = damped_square();
  SimulationImpl sim(s, RunOptions{});
  const double lattice_step = stable_time_step(s, 0.0, true);
  EXPECT_EQ(sim.stable_step(true), lattice_step);  // before any measurement: the lattice bound
  sim.measure_highest_frequency(300);
  EXPECT_GT(sim.highest_frequency(), 0.0);
  EXPECT_GT(sim.damping_frequency(), 0.0);
  EXPECT_EQ(sim.stable_step(true), stable_time_step(s, 0.0, true, sim.highest_frequency(),
                                                    sim.damping_frequency()));
  EXPECT_GT(sim.stable_step(true), 2.0 * lattice_step);  // w ~ 0.54 of the bound, dt ~ 1/w^2
  Scenario undamped = s;
  undamped.damping = {0.5, 0.0};  // mass-proportional only: no damped limit, nothing to measure
  SimulationImpl plain(undamped, RunOptions{});
  plain.measure_highest_frequency(300);
  EXPECT_EQ(plain.highest_frequency(), 0.0);
  EXPECT_EQ(plain.damping_frequency(), 0.0);
}

TEST(HighestFrequency, ARunGoesOnBitwiseAsWithoutTheMeasurement) {
  // Two twins step at one fixed dt; one measures in between with its own particles and cache.
  const Scenario s = damped_square();
  SimulationImpl measured(s, RunOptions{}), plain(s, RunOptions{});
  Forcing shaking;
  shaking.rayleigh = true;
  shaking.body = Vec2(-2.0, -9.80665);
  const double dt = plain.stable_step(true);
  for (SimulationImpl* sim : {&measured, &plain}) {
    sim->evaluate(dt, shaking);
    for (int n = 0; n < 20; ++n) sim->step(dt, shaking);
  }
  measured.measure_highest_frequency(50);
  for (SimulationImpl* sim : {&measured, &plain})
    for (int n = 0; n < 30; ++n) sim->step(dt, shaking);
  const Particles &a = measured.particles(), &b = plain.particles();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {     // real particles and ghosts
    EXPECT_EQ(a.position[i], b.position[i]) << i;  // bitwise
    EXPECT_EQ(a.velocity[i], b.velocity[i]) << i;
    EXPECT_EQ(a.acceleration[i], b.acceleration[i]) << i;
    EXPECT_EQ(a.stress[i].xx, b.stress[i].xx) << i;
    EXPECT_EQ(a.stress[i].xy, b.stress[i].xy) << i;
    EXPECT_EQ(a.density[i], b.density[i]) << i;
  }
}

TEST(HighestFrequency, TheDampingOperatorIsBoundedByTheElasticOne) {
  // K_d weights each particle's stress by beta_i / beta <= 1 and drops the base's: its highest
  // eigenvalue cannot exceed K's by much (equal where every weight is 1 and the base carries
  // little), and on the square at rest, where only the corners' C exceed the bound, it is close.
  const Scenario s = damped_square();
  const FrequencyEstimate elastic = estimate(s, 300, 1);
  const FrequencyEstimate damping = estimate(s, 300, 1, {}, FrequencyOperator::damping);
  EXPECT_LT(damping.residual, 1e-3);
  EXPECT_GT(damping.omega, 0.5 * elastic.omega);
  EXPECT_LT(damping.omega, 1.01 * elastic.omega);
  EXPECT_EQ(estimate(s, 60, 2, {}, FrequencyOperator::damping).omega,
            estimate(s, 60, 1, {}, FrequencyOperator::damping).omega);  // bitwise
}

TEST(HighestFrequency, StopsOnceConverged) {
  const FrequencyEstimate e = estimate(damped_square(), 5000, 1);
  EXPECT_LT(e.iterations, 5000);  // measured ~1000 on this square
  EXPECT_LT(e.residual, kFrequencyConverged);
}

TEST(HighestFrequency, DoesNotDependOnTheThreadCount) {
  const Scenario s = damped_square();
  const double one = estimate(s, 60, 1).omega;
  for (int threads : {2, 3}) EXPECT_EQ(estimate(s, 60, threads).omega, one) << threads;  // bitwise
}

TEST(HighestFrequency, AWarmStartFindsTheSameModeInFewIterations) {
  const Scenario s = damped_square();
  const FrequencyEstimate cold = estimate(s, 300, 1);
  const FrequencyEstimate warm = estimate(s, 40, 1, cold.mode);
  // The start has 10 % noise on top of the mode; 40 iterations damp it back below 1e-4.
  EXPECT_NEAR(warm.omega, cold.omega, 1e-4 * cold.omega);
}

// Runs 3000 damped steps of the square from its highest mode (1 mm/s) at `factor` times the damped
// limit of the measured frequency; true when the stability guard stopped it.
bool blows_up_at(double factor) {
  const Scenario s = damped_square();
  const FrequencyEstimate e = estimate(s, 300, 1);
  const FrequencyEstimate d = estimate(s, 300, 1, {}, FrequencyOperator::damping);
  SimulationImpl sim(s, RunOptions{});
  Particles& p = sim.particles();
  const double amplitude = 1e-3 * std::sqrt(static_cast<double>(p.soil));  // m/s per particle
  for (std::size_t i = 0; i < p.soil; ++i) p.velocity[i] = amplitude * e.mode[i];
  Forcing shaking;
  shaking.rayleigh = true;
  const double dt = factor * damped_limit(e.omega, d.omega);
  EXPECT_LT(dt, stable_time_step(s, 0.0, false));  // the damped limit binds, not the CFL one
  sim.evaluate(dt, shaking);
  try {
    for (int n = 0; n < 3000; ++n) sim.step(dt, shaking);
  } catch (const NumericalInstability&) {
    return true;
  }
  return false;
}

TEST(HighestFrequency, GivesTheDampedStabilityLimitOfTheStep) {
  // The limit dt^2 w_e^2 + 2 dt beta w_d^2 = 4 (damping.h), with the measured w_e and w_d,
  // separates stable from unstable steps of the whole solver. Bracket 0.95-1.2: the bound is
  // sufficient for two operators that do not commute, and the stiffness damping is the
  // constitutive stress rate of the step, not the oscillator's exact velocity term, so the
  // solver's limit lies some per cent above it. The solver runs at 0.8 of the formula.
  EXPECT_FALSE(blows_up_at(0.95));
  EXPECT_TRUE(blows_up_at(1.2));
}

}  // namespace
}  // namespace slopesph
