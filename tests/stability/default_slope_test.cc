// validation.md section 9: the default slope (45-degree face, 40 m high, on a 10 m foundation) of
// the seed soil at peak strength, by Bishop's simplified method over circles.
#include <gtest/gtest.h>

#include <cmath>

#include "stability/bishop.h"
#include "stability/limit_equilibrium.h"

namespace slopesph::stability {
namespace {

const LimitEquilibriumResult& default_slope() {
  static const LimitEquilibriumResult result = analyse(Scenario{}, LimitEquilibriumOptions{});
  return result;
}

double factor_of_safety_of(const SlipCircle& circle, int slices) {
  const Scenario scenario;
  const std::vector<SlipMass> masses =
      slip_masses(soil_section(scenario.geometry), circle, slices, 0.0);
  if (masses.size() != 1) return -1.0;  // the default slope's circles near the critical cut one
  const SlipMass* mass = &masses.front();
  const Strength strength{scenario.materials[0].cohesion_peak,
                          std::tan(scenario.materials[0].friction_angle_peak),
                          scenario.materials[0].density * scenario.gravity_loading.gravity};
  return bishop_factor_of_safety(*mass, circle, strength, 0.0);
}

TEST(DefaultSlope, StaticFactorOfSafetyIsTheReferences) {
  ASSERT_TRUE(default_slope().found);
  EXPECT_EQ(default_slope().method, "bishop_simplified");
  // 3 %: the reference comes from a grid search of unstated resolution; we measure 1.5655.
  EXPECT_NEAR(default_slope().critical.factor_of_safety, 1.57, 0.03 * 1.57);
}

TEST(DefaultSlope, CriticalCircleIsAToeCircleComingOutBehindTheCrest) {
  const CriticalCircle& c = default_slope().critical;
  // The reference: "passes just below the toe level and comes out behind the crest". The toe is
  // (30, 10), the crest edge (70, 50), the crest platform ends at x = 100.
  EXPECT_NEAR(c.exit.x(), 30.0, 1.0);  // 1 m: the exit sits at the toe itself
  EXPECT_NEAR(c.exit.y(), 10.0, 1e-6);
  const double lowest = c.circle.centre.y() - c.circle.radius;
  EXPECT_LT(lowest, 10.0);
  EXPECT_GT(lowest, 10.0 - 5.0);  // "just below": within 5 m of the toe level (reference 7.5 m)
  EXPECT_GT(c.entry.x(), 70.0);
  EXPECT_LT(c.entry.x(), 100.0);
  EXPECT_NEAR(c.entry.y(), 50.0, 1e-6);
  // The centre's x within 5 m of the reference's 45 m. Its height and the radius are not
  // determined to a few metres: the valley of F is flat along a line of centres from (45, 50)
  // up to (40, 72) (next test), so they are checked through F instead.
  EXPECT_NEAR(c.circle.centre.x(), 45.0, 5.0);
}

TEST(DefaultSlope, TheReferenceCircleLiesInTheSameFlatValley) {
  const double at_reference = factor_of_safety_of({Vec2(45.0, 50.0), 42.5}, 640);
  const double minimum = default_slope().critical.factor_of_safety;
  // The reference's circle is not below our minimum (0.1 %: its discretisation, 640 slices
  // against 40) and within 2 % above it (measured 1.588 against 1.5655: 1.4 %).
  EXPECT_GT(at_reference, minimum * (1.0 - 0.001));
  EXPECT_LT(at_reference, minimum * 1.02);
}

TEST(DefaultSlope, FortySlicesAgreeWithSixHundredAndForty) {
  const SlipCircle& critical = default_slope().critical.circle;
  // 0.1 %: the documented discretisation error of the default slice count.
  EXPECT_NEAR(factor_of_safety_of(critical, 40), factor_of_safety_of(critical, 640),
              0.001 * default_slope().critical.factor_of_safety);
}

TEST(DefaultSlope, PseudoStaticFactorsOfSafetyAreTheReferences) {
  const double reference[] = {1.36, 1.19, 1.05, 0.94, 0.85, 0.78};  // kh = 0.1 ... 0.6
  const auto& pseudo = default_slope().pseudo_static;
  ASSERT_EQ(pseudo.size(), 6u);
  for (std::size_t i = 0; i < pseudo.size(); ++i) {
    EXPECT_NEAR(pseudo[i].seismic_coefficient, 0.1 * static_cast<double>(i + 1), 1e-12);
    // 3 %, as for the static value (we measure 1.1 to 1.5 % below the references).
    EXPECT_NEAR(pseudo[i].critical.factor_of_safety, reference[i], 0.03 * reference[i]) << i;
  }
}

TEST(DefaultSlope, YieldCoefficientIsTheReferences) {
  // 0.02 (6 %): the reference reads "about 0.33"; we measure 0.3344.
  EXPECT_NEAR(default_slope().yield_coefficient, 0.33, 0.02);
  // The circle found for k_y has F = 1 there, to the Bishop iteration's convergence.
  EXPECT_NEAR(default_slope().yield_critical.factor_of_safety, 1.0, 1e-6);
}

TEST(DefaultSlope, YieldCoefficientIsWhereTheCriticalFactorOfSafetyCrossesOne) {
  // k_y comes from one search over each circle's own k at F = 1; a full search for the minimum
  // F at kh = k_y must then give 1 (0.2 %: two searches' convergence), and it must fall
  // monotonically with kh across k_y.
  LimitEquilibriumOptions options;
  const double ky = default_slope().yield_coefficient;
  options.seismic_coefficients = {ky - 0.02, ky, ky + 0.02};
  const LimitEquilibriumResult around = analyse(Scenario{}, options);
  EXPECT_NEAR(around.pseudo_static[1].critical.factor_of_safety, 1.0, 0.002);
  EXPECT_GT(around.pseudo_static[0].critical.factor_of_safety, 1.0);
  EXPECT_LT(around.pseudo_static[2].critical.factor_of_safety, 1.0);
}

TEST(DefaultSlope, TheSeismicCirclesAreHeldByTheRightWallAndTheAnswerSaysSo) {
  // The static circle comes out at x = 96.5 m, clear of the wall at 100 m; every seismic one and
  // the k_y one reach the wall (stability/limit_equilibrium.h: circles stay inside the model).
  const LimitEquilibriumResult& r = default_slope();
  EXPECT_FALSE(r.critical.at_domain_edge);
  EXPECT_TRUE(r.yield_critical.at_domain_edge);
  EXPECT_NEAR(r.yield_critical.entry.x(), 100.0, 0.2);  // kDomainEdgeFraction of 100 m
  for (const PseudoStaticResult& p : r.pseudo_static)
    EXPECT_TRUE(p.critical.at_domain_edge) << p.seismic_coefficient;
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_EQ(r.warnings[0].code, "critical_circle_at_domain_edge");
  // And the wall matters: with the crest platform 80 m long instead of 30, k_y falls from 0.334
  // to 0.278 (measured), while the static factor, whose circle the wall never held, stays.
  Scenario wide;
  wide.geometry.slope.crest_width = 80.0;
  LimitEquilibriumOptions options;
  options.seismic_coefficients = {};
  const LimitEquilibriumResult far = analyse(wide, options);
  EXPECT_LT(far.yield_coefficient, r.yield_coefficient - 0.03);
  EXPECT_NEAR(far.critical.factor_of_safety, r.critical.factor_of_safety, 1e-6);
}

}  // namespace
}  // namespace slopesph::stability
