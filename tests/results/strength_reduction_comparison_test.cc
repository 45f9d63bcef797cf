// The warning that sets the SPH strength-reduction factor of safety beside Bishop's
// (server/results/strength_reduction_comparison.h), on the default slope (Scenario{}: 45 degrees,
// the seed soil, Bishop 1.5655 at peak and 1.1875 at residual strength, docs/validation.md).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "server/results/strength_reduction_comparison.h"
#include "stability/limit_equilibrium.h"

namespace slopesph::results {
namespace {

double bishop(const Scenario& scenario) {
  stability::LimitEquilibriumOptions options;
  options.seismic_coefficients.clear();
  options.spencer = false;
  return stability::analyse(scenario, options).critical.factor_of_safety;
}

// A summary whose strength-reduction search bracketed `factor`.
Summary answered(double factor, bool bracketed = true) {
  Summary summary;
  summary.strength_reduction.present = true;
  summary.strength_reduction.bracketed = bracketed;
  summary.strength_reduction.factor_of_safety = factor;
  return summary;
}

Scenario soil_of_one_strength() {
  Scenario scenario;
  Material& soil = scenario.materials[0];
  soil.cohesion_residual = soil.cohesion_peak;
  soil.friction_angle_residual = soil.friction_angle_peak;
  return scenario;
}

TEST(StrengthReductionComparison, ABrittleSoilsLowFactorIsExplainedWithBishopAtResidual) {
  const Scenario scenario;  // the seed soil drops from 143.3 to 103.1 kPa at first yield
  Summary summary = answered(1.234);  // the SPH figure at 2 m (docs/validation.md)
  compare_strength_reduction(scenario, bishop(scenario), summary);
  ASSERT_EQ(summary.warnings.size(), 1u);
  EXPECT_EQ(summary.warnings[0].code, "strength_reduction_progressive_failure");
  const std::string& message = summary.warnings[0].message;
  // 1.234 / 1.5655 - 1 = -21.2 %, printed to the per cent.
  EXPECT_NE(message.find("21 % below Bishop's 1.57"), std::string::npos) << message;
  // Bishop at residual strength, 1.1875 on the default slope (the stability tests' figure),
  // printed to three digits.
  EXPECT_NE(message.find("residual strength gives 1.19"), std::string::npos) << message;
}

TEST(StrengthReductionComparison, AgreementWithinTenPerCentIsNotWarned) {
  const Scenario scenario;
  const double bishop_factor = bishop(scenario);
  for (double factor : {1.578, bishop_factor * 1.099, bishop_factor * 0.901}) {
    Summary summary = answered(factor);
    compare_strength_reduction(scenario, bishop_factor, summary);
    EXPECT_TRUE(summary.warnings.empty()) << factor;
  }
}

TEST(StrengthReductionComparison, ASoilOfOneStrengthThatDisagreesIsWarned) {
  const Scenario scenario = soil_of_one_strength();
  const double bishop_factor = bishop(scenario);
  for (double factor : {bishop_factor * 0.85, bishop_factor * 1.15}) {
    Summary summary = answered(factor);
    compare_strength_reduction(scenario, bishop_factor, summary);
    ASSERT_EQ(summary.warnings.size(), 1u) << factor;
    EXPECT_EQ(summary.warnings[0].code, "strength_reduction_disagrees");
    EXPECT_NE(summary.warnings[0].message.find(factor < bishop_factor ? "below" : "above"),
              std::string::npos);
  }
}

TEST(StrengthReductionComparison, NothingWithoutABracketedAnswer) {
  const Scenario scenario;
  Summary dynamic;  // a shaking run: no strength-reduction answer
  compare_strength_reduction(scenario, 1.5655, dynamic);
  Summary unbracketed = answered(std::nan(""), false);
  compare_strength_reduction(scenario, 1.5655, unbracketed);
  EXPECT_TRUE(dynamic.warnings.empty());
  EXPECT_TRUE(unbracketed.warnings.empty());
}

}  // namespace
}  // namespace slopesph::results
