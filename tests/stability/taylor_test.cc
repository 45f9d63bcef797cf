// validation.md section 6: Taylor's (1937) stability number for phi = 0, Ns = gamma Hc / c, so a
// slope of height H has F = Ns c / (gamma H). With phi = 0, Bishop's method over circles is the
// exact moment balance of a rigid circular block, Taylor's own mechanism, so the circles should
// reproduce his numbers closely; 3 % allows for his chart readings.
#include <gtest/gtest.h>

#include "stability/limit_equilibrium.h"

namespace slopesph::stability {
namespace {

constexpr double kHeight = 10.0;      // m
constexpr double kCohesion = 30.0e3;  // Pa

double stability_number(double face_angle_deg, double foundation_depth) {
  Scenario scenario;
  scenario.geometry.slope = {kHeight, degrees_to_radians(face_angle_deg), 60.0, 60.0,
                             foundation_depth};
  scenario.materials[0].cohesion_peak = kCohesion;
  scenario.materials[0].friction_angle_peak = 0.0;
  LimitEquilibriumOptions options;
  options.seismic_coefficients = {};
  const LimitEquilibriumResult result = analyse(scenario, options);
  EXPECT_TRUE(result.found);
  const double unit_weight = scenario.materials[0].density * scenario.gravity_loading.gravity;
  return result.critical.factor_of_safety * unit_weight * kHeight / kCohesion;
}

TEST(Taylor, SixtyDegreeSlopeFailsOnAToeCircleAtNs524) {
  // Steeper than 53 degrees the critical circle passes through the toe, whatever the depth of
  // the base below it: 10 m of foundation (measured 5.247).
  EXPECT_NEAR(stability_number(60.0, 10.0), 5.24, 0.03 * 5.24);
}

TEST(Taylor, FortyFiveDegreeSlopeOnADeepBaseFailsThroughTheBaseAtNs552) {
  // At 53 degrees or flatter the critical circle runs deep below the toe, and Ns falls to 5.52
  // as the base deepens: 4 H of foundation (measured 5.536).
  EXPECT_NEAR(stability_number(45.0, 4.0 * kHeight), 5.52, 0.03 * 5.52);
}

TEST(Taylor, AShallowerBaseOnlyRaisesTheFlatSlopesNumber) {
  // A firm base nearer the toe cuts off the deep circles: Ns at 45 degrees over 1 H of
  // foundation is above the deep-base value (measured 5.638 against 5.536).
  EXPECT_GT(stability_number(45.0, kHeight), stability_number(45.0, 4.0 * kHeight));
}

}  // namespace
}  // namespace slopesph::stability
