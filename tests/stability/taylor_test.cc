// validation.md section 6: Taylor's (1937) stability numbers. For phi = 0, Ns = gamma Hc / c, so a
// slope of height H has F = Ns c / (gamma H): 3.83 (vertical), 4.57 (75 degrees), 5.24 (60
// degrees), 5.52 (53 degrees or flatter, over a deep base), the chart values as tabulated in
// Taylor (1937, "Stability of earth slopes", J. Boston Soc. Civ. Eng. 24(3)) and reproduced in
// Taylor (1948, Fundamentals of Soil Mechanics, fig. 16.21). With phi = 0, Bishop's method over
// circles is the exact moment balance of a rigid circular block, Taylor's own mechanism, so
// the circles should reproduce his numbers; 3 %: his chart is read to two or three figures.
// Steeper than 53 degrees the critical circle is a toe circle; at 75 and 90 degrees its centre
// lies in front of the face, so the whole circle dips into the toe platform: only the piece
// above the face is the sliding mass (stability/slip_circle.h).
#include <gtest/gtest.h>

#include <cmath>

#include "stability/limit_equilibrium.h"

namespace slopesph::stability {
namespace {

constexpr double kHeight = 10.0;      // m
constexpr double kCohesion = 30.0e3;  // Pa

Scenario taylor_slope(double face_angle_deg, double foundation_depth, double height,
                      double phi_deg) {
  Scenario scenario;
  scenario.geometry.slope = {height, degrees_to_radians(face_angle_deg), 60.0, 60.0,
                             foundation_depth};
  scenario.materials[0].cohesion_peak = kCohesion;
  scenario.materials[0].friction_angle_peak = degrees_to_radians(phi_deg);
  return scenario;
}

double factor_of_safety(const Scenario& scenario) {
  LimitEquilibriumOptions options;
  options.seismic_coefficients = {};
  const LimitEquilibriumResult result = analyse(scenario, options);
  EXPECT_TRUE(result.found);
  return result.critical.factor_of_safety;
}

double stability_number(double face_angle_deg, double foundation_depth) {
  const Scenario scenario = taylor_slope(face_angle_deg, foundation_depth, kHeight, 0.0);
  const double unit_weight = scenario.materials[0].density * scenario.gravity_loading.gravity;
  return factor_of_safety(scenario) * unit_weight * kHeight / kCohesion;
}

TEST(Taylor, VerticalCutFailsOnAToeCircleAtNs383) {
  // Below Culmann's plane (Ns = 4): the circle's centre is in front of the face (measured
  // 3.831; 4.69 before the piece above the face was taken as a mass of its own).
  EXPECT_NEAR(stability_number(90.0, 10.0), 3.83, 0.03 * 3.83);
}

TEST(Taylor, SeventyFiveDegreeSlopeFailsOnAToeCircleAtNs457) {
  EXPECT_NEAR(stability_number(75.0, 10.0), 4.57, 0.03 * 4.57);  // measured 4.566 (was 4.68)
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

TEST(Taylor, ThirtyDegreeSlopeOnADeepBaseFailsThroughTheBaseAtNs552) {
  EXPECT_NEAR(stability_number(30.0, 4.0 * kHeight), 5.52, 0.03 * 5.52);  // measured 5.555
}

TEST(Taylor, AShallowerBaseOnlyRaisesTheFlatSlopesNumber) {
  // A firm base nearer the toe cuts off the deep circles: Ns at 45 degrees over 1 H of
  // foundation is above the deep-base value (measured 5.638 against 5.536).
  EXPECT_GT(stability_number(45.0, kHeight), stability_number(45.0, 4.0 * kHeight));
}

TEST(Taylor, VerticalCutWithTenDegreesOfFrictionStandsToHcOf383TanFortyFivePlusHalfPhi) {
  // validation.md 6: a vertical cut in c and phi stands to Hc = 3.83 (c / gamma) tan(45 + phi/2)
  // (4.56 c / gamma at phi = 10, as Taylor's chart at 90 degrees). At that height F = 1,
  // with F dividing c and tan(phi) alike, as in the chart; 3 %, the chart's reading.
  // Only phi = 10: at phi = 20 Bishop's simplified method gives F = 0.92 there, its slices near
  // the crest carrying tension (negative normal forces, which the friction circle of the chart
  // does not have); Duncan & Wright (2014, sec. 6.8) treat that with a tension crack, not
  // modelled here (measured at phi = 10: 0.98).
  const double phi = 10.0;
  const Scenario probe = taylor_slope(90.0, 10.0, kHeight, phi);
  const double unit_weight = probe.materials[0].density * probe.gravity_loading.gravity;
  const double hc = 3.83 * kCohesion / unit_weight * std::tan(degrees_to_radians(45.0 + phi / 2));
  EXPECT_NEAR(factor_of_safety(taylor_slope(90.0, 10.0, hc, phi)), 1.0, 0.03);
}

}  // namespace
}  // namespace slopesph::stability
