// Rayleigh damping coefficients (validation.md section 4) and the explicit time step they allow
// (sph-solids.md: stiffness-proportional damping shortens the stable step).
#include <cmath>

#include <gtest/gtest.h>

#include "solver/damping.h"
#include "solver/elasticity.h"

namespace slopesph {
namespace {

TEST(Damping, ValidationExampleFivePercentAtOneAndFiveHertz) {
  const RayleighDamping d = rayleigh_from_ratio(0.05, 1.0, 5.0);
  // validation.md: alpha = 0.5236 1/s, beta = 2.653e-3 s, printed to four digits.
  EXPECT_NEAR(d.alpha, 0.5236, 5e-5);
  EXPECT_NEAR(d.beta, 2.653e-3, 5e-7);
}

TEST(Damping, RatioRoundTripAtBothFrequencies) {
  for (double xi : {0.01, 0.05, 0.2}) {
    for (auto [f1, f2] : {std::pair{1.0, 5.0}, std::pair{0.5, 12.0}, std::pair{3.588, 3.588}}) {
      const RayleighDamping d = rayleigh_from_ratio(xi, f1, f2);
      // xi(w) = alpha / (2 w) + beta w / 2 equals xi at w1 and w2; round-off tolerance.
      EXPECT_NEAR(rayleigh_ratio(d, 2.0 * kPi * f1), xi, 1e-15);
      EXPECT_NEAR(rayleigh_ratio(d, 2.0 * kPi * f2), xi, 1e-15);
      // Between the two frequencies the ratio dips below xi; outside it rises above.
      if (f2 > f1) {
        EXPECT_LT(rayleigh_ratio(d, 2.0 * kPi * std::sqrt(f1 * f2)), xi);
        EXPECT_GT(rayleigh_ratio(d, 2.0 * kPi * 2.0 * f2), xi);
        EXPECT_GT(rayleigh_ratio(d, 2.0 * kPi * 0.5 * f1), xi);
      }
    }
  }
}

TEST(Damping, MinimumRatioIsSqrtAlphaBeta) {
  const RayleighDamping d{0.7, 4e-3};
  const double w_min = std::sqrt(d.alpha / d.beta);
  EXPECT_NEAR(rayleigh_ratio(d, w_min), std::sqrt(d.alpha * d.beta), 1e-15);  // round-off
  EXPECT_GT(rayleigh_ratio(d, 0.99 * w_min), rayleigh_ratio(d, w_min));
  EXPECT_GT(rayleigh_ratio(d, 1.01 * w_min), rayleigh_ratio(d, w_min));
  // Each term alone: mass-proportional falls as 1/w, stiffness-proportional grows as w.
  EXPECT_NEAR(rayleigh_ratio({d.alpha, 0.0}, 2.0), d.alpha / 4.0, 1e-16);
  EXPECT_NEAR(rayleigh_ratio({0.0, d.beta}, 2.0), d.beta, 1e-18);
}

Scenario small_model() {
  Scenario s;
  s.discretization.particle_spacing = 2.0;
  return s;
}

TEST(Damping, CflStepWithoutStiffnessDamping) {
  Scenario s = small_model();
  s.damping = {0.5, 0.0};
  const double h = 2.0 * 1.2;
  const double vp = p_wave_speed(s.materials[0]);
  // dt = C h / (Vp + |v|max); round-off tolerance.
  EXPECT_NEAR(stable_time_step(s, 0.0, true), 0.2 * h / vp, 1e-16);
  EXPECT_NEAR(stable_time_step(s, 50.0, true), 0.2 * h / (vp + 50.0), 1e-16);
  EXPECT_LT(stable_time_step(s, 50.0, true), stable_time_step(s, 0.0, true));
}

TEST(Damping, StiffnessDampingShortensTheStepAsTheDampedLimit) {
  Scenario s = small_model();
  const double cfl_step = stable_time_step(s, 0.0, false);
  const double w_max = max_lattice_frequency(s);
  EXPECT_NEAR(w_max, 2.0 * p_wave_speed(s.materials[0]) / 2.0, 1e-12);  // 2 Vp / dp, rad/s
  double previous = cfl_step;
  for (double beta : {1e-5, 1e-4, 3e-4, 1e-3, 3e-3, 1e-2}) {
    s.damping = {0.0, beta};
    const double dt = stable_time_step(s, 0.0, true);
    const double xi = beta * w_max / 2.0;  // damping ratio of the highest lattice mode
    const double damped = 0.8 * (2.0 / w_max) * (std::sqrt(1.0 + xi * xi) - xi);
    // Central difference with damping (Belytschko et al.): dt <= (2 / w)(sqrt(1 + xi^2) - xi),
    // with the solver's 0.8 margin; round-off tolerance.
    EXPECT_NEAR(dt, std::min(cfl_step, damped), 1e-16) << "beta = " << beta;
    EXPECT_LE(dt, previous) << "beta = " << beta;
    previous = dt;
    // Outside shaking (Rayleigh off) beta does not limit the step.
    EXPECT_EQ(stable_time_step(s, 0.0, false), cfl_step);
  }
  // beta = 0.01 s: xi = 5.7 at w_max and the damped limit is ~0.29 of the CFL step, so it binds.
  EXPECT_LT(previous, 0.5 * cfl_step);
}

}  // namespace
}  // namespace slopesph
