// The words of report.pdf's first page (server/plots/report_text.h) say what the run modelled:
// its base, its groundwater and, for a strength-reduction run, its search and its answer instead
// of a motion it did not apply.
#include <gtest/gtest.h>

#include <string>

#include "server/plots/report_text.h"

namespace slopesph::plots {
namespace {

using nlohmann::json;

const json kSlope = {{"type", "slope"}, {"height_m", 40}, {"angle_deg", 45},
                     {"crest_width_m", 30}, {"toe_width_m", 30}, {"foundation_depth_m", 10}};

std::string row(const std::vector<ReportRow>& rows, const std::string& label) {
  for (const ReportRow& r : rows)
    if (r.label == label) return r.value;
  return "(no row " + label + ")";
}

ReportText text_of(const json& scenario, const json& summary = json::object()) {
  return report_text(scenario, summary, ReportProvenance{});
}

TEST(ReportText, NamesTheBaseTheSoilStandsOn) {
  const json rigid = {{"geometry", kSlope}, {"base", {{"type", "rigid"}}}};
  EXPECT_NE(row(text_of(rigid).scenario, "geometry").find("soil on a rigid base"),
            std::string::npos);
  const json compliant = {{"geometry", kSlope},
                          {"base", {{"type", "compliant"}, {"youngs_modulus_pa", 5e9}}}};
  const std::string words = row(text_of(compliant).scenario, "geometry");
  EXPECT_NE(words.find("on a compliant base"), std::string::npos) << words;
  EXPECT_NE(words.find("E 5000 MPa"), std::string::npos) << words;
  EXPECT_EQ(words.find("rigid"), std::string::npos) << words;
}

TEST(ReportText, SaysWhetherTheGroundIsDryOrWhereItsWaterTableIs) {
  EXPECT_EQ(row(text_of({{"geometry", kSlope}}).scenario, "groundwater"), "none (dry ground)");
  const json wet = {
      {"geometry", kSlope},
      {"material", {{"density_kg_m3", 1610}, {"saturated_density_kg_m3", 1900}}},
      {"water_table",
       {{"vertices_m", {{0, 20}, {100, 30}}}, {"pore_pressure", "parallel_seepage"}}}};
  const ReportText text = text_of(wet);
  EXPECT_EQ(row(text.scenario, "groundwater"),
            "phreatic line of 2 vertices, pore pressure of seepage parallel to it below it; "
            "drained: no pore-pressure generation under shaking");
  EXPECT_EQ(row(text.scenario, "soil").rfind("1610 kg/m3 (1900 saturated), E", 0), 0u)
      << row(text.scenario, "soil");
}

TEST(ReportText, AStrengthReductionRunGivesItsSearchAndItsFactor) {
  const json scenario = {{"geometry", kSlope},
                         {"analysis", "strength_reduction"},
                         {"ground_motion", {{"type", "sine"}, {"amplitude_gal", 600}}},
                         {"strength_reduction",
                          {{"lowest_factor", 1}, {"highest_factor", 2}, {"factor_tolerance", 0.05},
                           {"hold_s", 1}, {"failure_displacement_m", 0.01}}}};
  const json summary = {{"strength_reduction_factor_of_safety", 1.23438},
                        {"strength_reduction_stable_factor", 1.21875},
                        {"strength_reduction_failed_factor", 1.25},
                        {"strength_reduction_trial_count", 7},
                        {"simulated_time_s", 0}};
  const ReportText text = text_of(scenario, summary);
  const std::string motion = row(text.scenario, "base motion");
  EXPECT_EQ(motion.rfind("none: strength reduction, trial factors F from 1 to 2", 0), 0u)
      << motion;
  EXPECT_EQ(motion.find("gal"), std::string::npos) << "the sine it does not apply: " << motion;
  ASSERT_FALSE(text.answers.empty());
  EXPECT_EQ(text.answers[0].label, "factor of safety (SPH strength reduction)");
  EXPECT_EQ(text.answers[0].value, "1.23438 (stood 1.21875, failed 1.25)");
  EXPECT_EQ(row(text.run, "strength-reduction trials"), "7");
  EXPECT_EQ(row(text.run, "shaking simulated"), "(no row shaking simulated)");
}

TEST(ReportText, AShakingRunHasNoStrengthReductionRows) {
  const json summary = {{"simulated_time_s", 20}};
  const ReportText text = text_of({{"geometry", kSlope}}, summary);
  EXPECT_EQ(row(text.answers, "factor of safety (SPH strength reduction)"),
            "(no row factor of safety (SPH strength reduction))");
  EXPECT_EQ(row(text.run, "shaking simulated"), "20 s");
}

}  // namespace
}  // namespace slopesph::plots
