// Issue 15, item 2: the factor of safety by SPH strength reduction (solver/strength_reduction.h)
// against Bishop's simplified method (stability/) on the default slope with the seed soil, at a
// coarse spacing so that the search takes seconds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "solver/strength_reduction.h"
#include "stability/limit_equilibrium.h"

namespace slopesph {
namespace {

// The default slope (40 m high, 45 degrees, seed soil) at 2 m: 750 soil particles. A 2 s ramp
// instead of the seed's 5 s: the loading damping keeps it quasi-static either way (the trials'
// hold displacements differ by under 2 mm), and the search takes a third of the time.
Scenario coarse_default_slope() {
  Scenario s;
  s.analysis = Analysis::strength_reduction;
  s.discretization.particle_spacing = 2.0;
  s.gravity_loading.duration = 2.0;
  // A bracket that holds both answers below with room either side, and a tolerance that keeps
  // each search to 7 trials; 0.05 is 3 % of Bishop's answer, well within the 10 %.
  s.strength_reduction.lowest_factor = 1.0;
  s.strength_reduction.highest_factor = 2.0;
  s.strength_reduction.factor_tolerance = 0.05;
  return s;
}

// The soil Bishop's method assumes: peak strength everywhere, no drop to residual.
Scenario without_strength_drop(Scenario s) {
  s.materials[0].cohesion_residual = s.materials[0].cohesion_peak;
  s.materials[0].friction_angle_residual = s.materials[0].friction_angle_peak;
  return s;
}

// The seed soil at its residual strength throughout, for Bishop's lower bound.
Scenario at_residual_strength(Scenario s) {
  s.materials[0].cohesion_peak = s.materials[0].cohesion_residual;
  s.materials[0].friction_angle_peak = s.materials[0].friction_angle_residual;
  return s;
}

double bishop_factor_of_safety(const Scenario& s) {
  const stability::LimitEquilibriumResult r =
      stability::analyse(s, stability::LimitEquilibriumOptions{});
  return r.found ? r.critical.factor_of_safety : std::numeric_limits<double>::quiet_NaN();
}

// Records the largest trial number the progress reports named.
struct TrialCounter : Observer {
  int trials_seen = 0;
  void on_progress(const Progress& p) override { trials_seen = std::max(trials_seen, p.trial); }
};

struct Search {
  StrengthReductionResult result;
  int trials_seen = 0;
};

Search search(const Scenario& scenario) {
  TrialCounter counter;
  CancelToken cancel;
  Search s{run_strength_reduction(scenario, RunOptions{1}, counter, cancel), 0};
  s.trials_seen = counter.trials_seen;
  return s;
}

TEST(StrengthReduction, ReducedStrengthDividesCohesionAndTanPhiAndKeepsTheApex) {
  Material m;
  m.tensile_strength = 50.0e3;
  const Material r = reduced_strength(m, 2.0);
  EXPECT_DOUBLE_EQ(r.cohesion_peak, m.cohesion_peak / 2.0);
  EXPECT_DOUBLE_EQ(r.cohesion_residual, m.cohesion_residual / 2.0);
  EXPECT_NEAR(std::tan(r.friction_angle_peak), std::tan(m.friction_angle_peak) / 2.0, 1e-15);
  EXPECT_NEAR(std::tan(r.friction_angle_residual), std::tan(m.friction_angle_residual) / 2.0,
              1e-15);
  EXPECT_DOUBLE_EQ(r.tensile_strength, 25.0e3);
  // The apex c cot(phi) is unchanged: the reduction scales c and tan(phi) alike (1e-12
  // relative: two roundings).
  EXPECT_NEAR(r.cohesion_peak / std::tan(r.friction_angle_peak),
              m.cohesion_peak / std::tan(m.friction_angle_peak),
              1e-12 * m.cohesion_peak / std::tan(m.friction_angle_peak));
  EXPECT_EQ(reduced_strength(Material{}, 1.5).tensile_strength,
            std::numeric_limits<double>::infinity());
}

TEST(StrengthReduction, ExpectedTrialsCountsTheBisection) {
  StrengthReduction s;  // [0.5, 3], 0.02: 2.5 / 0.02 = 125 -> 7 halvings, plus the two ends
  EXPECT_EQ(expected_trials(s), 9);
}

// ctest runs each test in a process of its own: one search per test.
TEST(StrengthReduction, AgreesWithBishopOnTheDefaultSlopeAtPeakStrength) {
  const Search peak = search(without_strength_drop(coarse_default_slope()));
  const StrengthReductionAnswer& a = peak.result.answer;
  ASSERT_TRUE(a.bracketed);
  const double bishop = bishop_factor_of_safety(without_strength_drop(coarse_default_slope()));
  ASSERT_TRUE(std::isfinite(bishop));
  std::printf("SPH strength reduction, 2 m, peak strength: F = %.4f (stood %.4f, failed %.4f); "
              "Bishop %.4f\n",
              a.factor_of_safety, a.stable_factor, a.failed_factor, bishop);
  // The 10 %, on the soil both methods then describe (peak strength, no drop). They
  // still differ by the 2 m lattice, the failure criterion's threshold (a slope creeping below
  // it stands) and Bishop's circles against the SPH band's free shape (docs/validation.md).
  EXPECT_NEAR(a.factor_of_safety, bishop, 0.10 * bishop);
  EXPECT_LE(a.failed_factor - a.stable_factor,
            coarse_default_slope().strength_reduction.factor_tolerance + 1e-12);
  // Each trial reported its number in the progress.
  EXPECT_EQ(static_cast<int>(a.trials.size()), peak.trials_seen);
  // The bisection's bracket holds: every F at or below the standing one stood, every F at or
  // above the failing one failed.
  for (const StrengthTrial& t : a.trials) {
    if (t.factor <= a.stable_factor) {
      EXPECT_EQ(t.outcome, StrengthTrial::Outcome::stood) << "F = " << t.factor;
    }
    if (t.factor >= a.failed_factor) {
      EXPECT_TRUE(t.failed()) << "F = " << t.factor;
    }
  }
  // The mechanism is the failing trial nearest the limit state, and across the limit state the
  // soil flows: that trial has sheared and moved more than the standing one next to it.
  ASSERT_TRUE(peak.result.has_mechanism);
  const auto at = [&](double factor) {
    for (const StrengthTrial& t : a.trials)
      if (t.factor == factor) return t;
    return StrengthTrial{};
  };
  const StrengthTrial failed = at(a.failed_factor), stood = at(a.stable_factor);
  EXPECT_EQ(peak.result.mechanism.max_plastic_strain, failed.max_plastic_strain);
  EXPECT_EQ(peak.result.mechanism_state.plastic_strain.size(),
            peak.result.mechanism_state.position.size());
  EXPECT_GT(failed.max_plastic_strain, stood.max_plastic_strain);
  EXPECT_GT(failed.hold_displacement, stood.hold_displacement);
}

TEST(StrengthReduction, TheSeedSoilsStrengthDropLowersItBetweenBishopAtResidualAndAtPeak) {
  const StrengthReductionAnswer& a = search(coarse_default_slope()).result.answer;
  ASSERT_TRUE(a.bracketed);
  const double peak = bishop_factor_of_safety(coarse_default_slope());
  const double residual = bishop_factor_of_safety(at_residual_strength(coarse_default_slope()));
  std::printf("SPH strength reduction, 2 m, seed soil: F = %.4f (stood %.4f, failed %.4f); "
              "Bishop %.4f at peak, %.4f at residual\n",
              a.factor_of_safety, a.stable_factor, a.failed_factor, peak, residual);
  // Soil that yields drops to residual / F (seed eq. 17's drop at first yield), so the slope
  // fails progressively before peak strength is mobilised along a whole surface: below Bishop at
  // peak (which ignores the drop) and above Bishop at residual throughout (which ignores that
  // most of the soil never yields). Bounds without margin: each is a limit of the mechanism.
  EXPECT_LT(a.factor_of_safety, peak);
  EXPECT_GT(a.factor_of_safety, residual);
}

}  // namespace
}  // namespace slopesph
