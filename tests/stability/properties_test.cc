// Properties any limit equilibrium of circles must have: the factor of safety grows with the
// strength and falls with the seismic coefficient; every slope of a sweep of angles and heights
// has a finite critical circle; a cohesionless slope tends to the infinite slope
// (validation.md section 5: F = tan(phi) / tan(beta), k_y = tan(phi - beta)).
#include <gtest/gtest.h>

#include <cmath>

#include "stability/limit_equilibrium.h"

namespace slopesph::stability {
namespace {

LimitEquilibriumResult analyse_slope(double angle_deg, double height, double cohesion,
                                     double phi_deg, std::vector<double> kh = {}) {
  Scenario scenario;
  scenario.geometry.slope.face_angle = degrees_to_radians(angle_deg);
  scenario.geometry.slope.height = height;
  scenario.materials[0].cohesion_peak = cohesion;
  scenario.materials[0].friction_angle_peak = degrees_to_radians(phi_deg);
  LimitEquilibriumOptions options;
  options.seismic_coefficients = std::move(kh);
  return analyse(scenario, options);
}

TEST(Properties, FactorOfSafetyGrowsWithCohesionAndFriction) {
  const double base = analyse_slope(45.0, 40.0, 143.3e3, 5.9).critical.factor_of_safety;
  // Strictly: a stronger soil raises the factor of every circle, so the minimum too.
  EXPECT_GT(analyse_slope(45.0, 40.0, 1.2 * 143.3e3, 5.9).critical.factor_of_safety, base);
  EXPECT_GT(analyse_slope(45.0, 40.0, 143.3e3, 10.0).critical.factor_of_safety, base);
  EXPECT_LT(analyse_slope(45.0, 40.0, 0.8 * 143.3e3, 5.9).critical.factor_of_safety, base);
}

TEST(Properties, FactorOfSafetyFallsWithTheSeismicCoefficient) {
  const LimitEquilibriumResult r = analyse_slope(45.0, 40.0, 143.3e3, 5.9, {0.05, 0.15, 0.25});
  double previous = r.critical.factor_of_safety;
  for (const PseudoStaticResult& p : r.pseudo_static) {
    EXPECT_LT(p.critical.factor_of_safety, previous) << p.seismic_coefficient;
    previous = p.critical.factor_of_safety;
  }
}

TEST(Properties, EverySlopeOfTheSweepHasAFiniteCriticalCircle) {
  for (const double angle : {30.0, 37.5, 45.0, 52.5, 60.0}) {
    for (const double height : {10.0, 20.0, 40.0}) {
      const LimitEquilibriumResult r = analyse_slope(angle, height, 143.3e3, 5.9);
      ASSERT_TRUE(r.found) << angle << " " << height;
      EXPECT_TRUE(std::isfinite(r.critical.factor_of_safety)) << angle << " " << height;
      EXPECT_GT(r.critical.factor_of_safety, 0.0);
      // The seed soil stands in all of them: F > 1 (the vertical-cut bound, 38.5 m, is far
      // above every height here at these angles).
      EXPECT_GT(r.critical.factor_of_safety, 1.0) << angle << " " << height;
      // Steeper or higher, less safe (same soil).
      if (angle > 30.0) {
        const double flatter = analyse_slope(angle - 7.5, height, 143.3e3, 5.9)
                                   .critical.factor_of_safety;
        EXPECT_LT(r.critical.factor_of_safety, flatter) << angle << " " << height;
      }
    }
  }
}

TEST(Properties, CohesionlessSlopeTendsToTheInfiniteSlope) {
  const double beta = 25.0, phi = 35.0;
  const LimitEquilibriumResult r = analyse_slope(beta, 20.0, 0.0, phi);
  const double infinite = std::tan(degrees_to_radians(phi)) / std::tan(degrees_to_radians(beta));
  // Circles are never flatter than the face, so F is above the infinite slope's; 3 %: the
  // minimum depth (1 % of the height) keeps the circle from shrinking to the surface.
  EXPECT_GE(r.critical.factor_of_safety, infinite * (1.0 - 1e-3));
  EXPECT_LT(r.critical.factor_of_safety, infinite * 1.03);
  // k_y = tan(phi - beta) (validation.md 5), within 5 %: the same reason.
  EXPECT_NEAR(r.yield_coefficient, std::tan(degrees_to_radians(phi - beta)),
              0.05 * std::tan(degrees_to_radians(phi - beta)));
}

}  // namespace
}  // namespace slopesph::stability
