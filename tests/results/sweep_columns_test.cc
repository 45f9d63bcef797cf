// A sweep's table tabulates what its members' summaries hold: a strength-reduction sweep's
// factors of safety, not only a dynamic run's values (server/results/summary_fields.h,
// server/sweeps/sweep_table.h; the CLI's summary.csv and GET /sweeps/{id}/summary both use them).
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "server/results/summary_fields.h"
#include "server/sweeps/sweep_table.h"

namespace slopesph {
namespace {

bool has(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

TEST(SweepColumns, ADynamicSweepHasTheDynamicRunsValues) {
  const std::vector<std::string> names = results::summary_field_names(false);
  ASSERT_EQ(names.size(), results::summary_fields(Summary{}).size());
  EXPECT_EQ(names.front(), results::summary_fields(Summary{}).front().name);
  EXPECT_FALSE(has(names, results::kStrengthReductionFactorName));
}

TEST(SweepColumns, AStrengthReductionSweepHasItsFactorsAfterThem) {
  const std::vector<std::string> dynamic = results::summary_field_names(false);
  const std::vector<std::string> names = results::summary_field_names(true);
  ASSERT_GT(names.size(), dynamic.size());
  EXPECT_TRUE(std::equal(dynamic.begin(), dynamic.end(), names.begin()));
  for (const char* name : {"strength_reduction_factor_of_safety", "strength_reduction_stable_factor",
                           "strength_reduction_failed_factor", "strength_reduction_bracketed",
                           "strength_reduction_trial_count"})
    EXPECT_TRUE(has(names, name)) << name;
}

TEST(SweepColumns, TheMembersSummariesSayWhichTableItIs) {
  std::vector<sweeps::SweepRow> rows = {
      {0, "", "failed", nlohmann::json::object(), nlohmann::ordered_json()},
      {1, "", "successful", nlohmann::json::object(), {{"crest_displacement_m", 6.65}}}};
  EXPECT_FALSE(sweeps::any_summary_has(rows, results::kStrengthReductionFactorName));
  rows.push_back({2, "", "successful", nlohmann::json::object(),
                  {{"crest_displacement_m", 0.03}, {"strength_reduction_factor_of_safety", 1.23}}});
  ASSERT_TRUE(sweeps::any_summary_has(rows, results::kStrengthReductionFactorName));
  const sweeps::SweepColumns columns{{}, results::summary_field_names(true)};
  const std::string csv = sweeps::sweep_csv(columns, rows);
  EXPECT_NE(csv.find(",strength_reduction_factor_of_safety"), std::string::npos);
  EXPECT_NE(csv.find(",1.23"), std::string::npos) << csv;
}

}  // namespace
}  // namespace slopesph
