// run_job on a real (tiny) solver run: the three files, progress stages, and the rule that result
// files appear complete or not at all, whether the run finishes, is cancelled or diverges.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <cmath>
#include <fstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "server/results/engineering_answers.h"
#include "server/results/result_metadata.h"
#include "server/results/run_job.h"
#include "solver/simulation.h"
#include "tests/results/h5_reader.h"
#include "tests/results/tiny_scenario.h"

namespace slopesph::results {
namespace {

namespace fs = std::filesystem;
using testing::H5Reader;

constexpr const char* kScenarioJson = R"({"name": "tiny-slope"})";

class RunJobTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           (std::string("slopesph-run-job-") + info->name() + "-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::vector<std::string> files_in_dir() const {
    std::vector<std::string> names;
    if (!fs::exists(dir_)) return names;
    for (const auto& entry : fs::directory_iterator(dir_)) {
      names.push_back(entry.path().filename().string());
    }
    return names;
  }

  fs::path dir_;
};

TEST_F(RunJobTest, WritesTheThreeFilesOfACompleteRun) {
  const Scenario scenario = testing::tiny_slope_scenario();
  const JobResult result = run_job(scenario, kScenarioJson, dir_, {}, CancelToken{});
  const JobFiles& files = result.files;
  EXPECT_EQ(files.hdf5, dir_ / "result.h5");
  EXPECT_EQ(files.xdmf, dir_ / "result.xdmf");
  EXPECT_EQ(files.summary, dir_ / "summary.json");
  // The three, the CSV tables, the 4 pictures, the report, and no temporary left behind.
  EXPECT_EQ(files_in_dir().size(), 3u + files.tables.size() + 4u + 1u);
  EXPECT_TRUE(fs::exists(dir_ / "report.pdf"));
  EXPECT_EQ(files.tables.size(), 3u);  // monitors, energy, input motion

  H5Reader file(files.hdf5);
  // Frames every 0.125 s over 0.5 s of shaking, both ends included.
  EXPECT_EQ(file.integer_attribute("/frames", "count"), 5);
  EXPECT_EQ(file.double_attribute("/frames/000000", "time_s"), 0.0);
  EXPECT_DOUBLE_EQ(file.double_attribute("/frames/000004", "time_s"), 0.5);
  EXPECT_FALSE(file.exists("/frames/000005"));
  EXPECT_EQ(file.string_attribute("/metadata", "scenario"), kScenarioJson);
  EXPECT_EQ(file.string_attribute("/metadata", "code_version"), code_version());
  EXPECT_EQ(file.string_attribute("/metadata", "scenario_name"), "tiny-slope");

  std::ifstream summary_file(files.summary);
  const nlohmann::json summary = nlohmann::json::parse(summary_file);
  EXPECT_EQ(summary.at("steps").get<std::int64_t>(), file.integer_attribute("/summary", "steps"));
  EXPECT_DOUBLE_EQ(summary.at("simulated_time_s").get<double>(), 0.5);
  // What run_job returns is what the files say.
  EXPECT_EQ(summary.at("steps").get<long>(), result.summary.steps);
  // summary.json keeps 6 significant digits (summary_fields.h); result.h5 every one.
  EXPECT_NEAR(summary.at("energy_work_in_j_per_m").get<double>(), result.summary.energy.work_in,
              5e-6 * std::abs(result.summary.energy.work_in));
  EXPECT_EQ(file.double_attribute("/summary", "energy_work_in_j_per_m"),
            result.summary.energy.work_in);
  EXPECT_TRUE(summary.at("job_id").is_null());  // run_job without a job id, as the CLI
  EXPECT_EQ(summary.at("scenario_name"), "tiny-slope");
  EXPECT_EQ(file.double_attribute("/summary", "energy_balance_error"),
            result.summary.energy.balance_error);
  const nlohmann::json& warnings = summary.at("warnings");
  ASSERT_EQ(warnings.size(), result.summary.warnings.size());
  for (std::size_t i = 0; i < warnings.size(); ++i) {
    EXPECT_EQ(warnings[i].at("code"), result.summary.warnings[i].code);
    EXPECT_EQ(warnings[i].at("message"), result.summary.warnings[i].message);
  }
  EXPECT_EQ(file.shape("/summary/warnings"), (std::vector<std::size_t>{warnings.size()}));
}

// Every run carries the closed-form answers beside its SPH numbers, in both files: they are the
// stability and newmark libraries' own (verified in tests/stability and tests/verification), so
// here only that they are there, finite and consistent.
TEST_F(RunJobTest, TheSummaryCarriesTheLimitEquilibriumAndNewmarkAnswers) {
  const JobResult result =
      run_job(testing::tiny_slope_scenario(), kScenarioJson, dir_, {}, CancelToken{});
  const LimitEquilibriumAnswers& answers = result.summary.limit_equilibrium;
  EXPECT_GT(answers.factor_of_safety, 0.0);
  EXPECT_TRUE(std::isfinite(answers.yield_coefficient));
  EXPECT_GT(answers.circle_radius, 0.0);
  // A positive k_y gives a displacement (0 when the motion never exceeds it), never NaN.
  if (answers.yield_coefficient > 0.0) {
    EXPECT_GE(answers.newmark_displacement, 0.0);
  }
  H5Reader file(result.files.hdf5);
  EXPECT_EQ(file.double_attribute("/summary", "limit_equilibrium_factor_of_safety"),
            answers.factor_of_safety);
  EXPECT_EQ(file.double_attribute("/summary", "critical_circle_radius_m"), answers.circle_radius);
  std::ifstream summary_file(result.files.summary);
  const nlohmann::json summary = nlohmann::json::parse(summary_file);
  EXPECT_NEAR(summary.at("yield_coefficient_kh").get<double>(), answers.yield_coefficient,
              5e-6 * std::abs(answers.yield_coefficient));  // 6 significant digits
  // Spencer's answers beside Bishop's (stability/spencer.h), in both files.
  EXPECT_EQ(file.double_attribute("/summary", "spencer_factor_of_safety"),
            answers.spencer_factor_of_safety);
  EXPECT_TRUE(summary.contains("spencer_interslice_force_angle_deg"));
  EXPECT_TRUE(summary.contains("spencer_yield_coefficient_kh"));
}

TEST(EngineeringAnswers, AKyCircleHeldByTheSideWallIsAWarningOfTheSummary) {
  // The default slope's k_y circle comes out at the right wall, x = 100 m
  // (tests/stability/default_slope_test.cc): the summary says so beside the figures.
  Summary summary;
  add_engineering_answers(Scenario{}, summary);
  // Two warnings: this one, and Spencer's (next test).
  ASSERT_EQ(summary.warnings.size(), 2u);
  EXPECT_EQ(summary.warnings[0].code, "critical_circle_at_domain_edge");
  EXPECT_NE(summary.warnings[0].message.find("k_y"), std::string::npos);
  EXPECT_EQ(summary.warnings[0].message.find("static"), std::string::npos);  // 96.5 m: clear
}

TEST(EngineeringAnswers, SpencersFiguresStandBesideBishops) {
  // The default slope (tests/stability/spencer_test.cc): Spencer's least F 1.6136 at theta
  // -2.5 degrees, his k_y 0.3296; he has no solution on Bishop's circle, so that figure is over
  // other circles, and the summary says so.
  Summary summary;
  add_engineering_answers(Scenario{}, summary);
  const LimitEquilibriumAnswers& a = summary.limit_equilibrium;
  EXPECT_NEAR(a.spencer_factor_of_safety, 1.6136, 1e-4);  // the search's convergence
  EXPECT_NEAR(a.spencer_interslice_angle * 180.0 / kPi, -2.47, 0.05);
  EXPECT_NEAR(a.spencer_yield_coefficient, 0.3296, 1e-4);
  ASSERT_EQ(summary.warnings.size(), 2u);
  EXPECT_EQ(summary.warnings[1].code, "spencer_off_bishop_circle");
}

TEST_F(RunJobTest, ReportsEveryStageInOrder) {
  std::vector<Stage> stages;
  double last_time = -1.0;
  bool time_went_back = false;
  JobOptions options;
  options.on_progress = [&](const Progress& progress) {
    if (stages.empty() || stages.back() != progress.stage) stages.push_back(progress.stage);
    time_went_back = time_went_back || progress.time < last_time;
    last_time = progress.time;
  };
  run_job(testing::tiny_slope_scenario(), kScenarioJson, dir_, options, CancelToken{});
  EXPECT_EQ(stages,
            (std::vector<Stage>{Stage::gravity, Stage::shaking, Stage::writing, Stage::done}));
  EXPECT_FALSE(time_went_back);
  EXPECT_DOUBLE_EQ(last_time, 1.0);  // 0.5 s gravity + 0.5 s shaking
}

TEST_F(RunJobTest, NoResultFileExistsBeforeTheRunCompletes) {
  bool checked_while_solving = false;
  bool result_visible_early = false;
  bool temporary_missing = false;
  JobOptions options;
  options.progress_interval_s = 0.0;  // every report the solver makes
  options.on_progress = [&](const Progress& progress) {
    if (progress.stage == Stage::done) return;
    checked_while_solving = true;
    for (const char* name : {"result.h5", "result.xdmf", "summary.json", "final.png"}) {
      result_visible_early = result_visible_early || fs::exists(dir_ / name);
    }
    temporary_missing = temporary_missing || !fs::exists(dir_ / "result.h5.tmp");
  };
  run_job(testing::tiny_slope_scenario(), kScenarioJson, dir_, options, CancelToken{});
  EXPECT_TRUE(checked_while_solving);
  EXPECT_FALSE(result_visible_early);
  EXPECT_FALSE(temporary_missing);
}

TEST_F(RunJobTest, CancelledRunLeavesNoResultFiles) {
  // A previous run's files must not pass for this run's.
  fs::create_directories(dir_);
  for (const char* name :
       {"result.h5", "result.xdmf", "summary.json", "result.xdmf.tmp", "summary.json.tmp",
        "final.png", "energy.png.tmp", "report.pdf", "report.pdf.tmp"}) {
    std::ofstream(dir_ / name) << "stale";  // a finished run, and one that was killed
  }
  CancelToken cancel;
  JobOptions options;
  options.progress_interval_s = 0.0;
  options.on_progress = [&](const Progress& progress) {
    if (progress.stage == Stage::shaking) cancel.cancel();
  };
  EXPECT_THROW(run_job(testing::tiny_slope_scenario(), kScenarioJson, dir_, options, cancel),
               Cancelled);
  EXPECT_TRUE(files_in_dir().empty());
}

TEST_F(RunJobTest, DivergedRunRaisesInstabilityAndLeavesNoResultFiles) {
  Scenario scenario = testing::tiny_slope_scenario();
  scenario.time_integration.cfl = 5.0;  // far past the explicit stability limit
  EXPECT_THROW(run_job(scenario, kScenarioJson, dir_, {}, CancelToken{}), NumericalInstability);
  EXPECT_TRUE(files_in_dir().empty());
}

TEST_F(RunJobTest, UnwritableOutputIsAnIoErrorNotACrash) {
  fs::create_directories(dir_);
  std::ofstream(dir_ / "not-a-folder") << "x";
  EXPECT_THROW(run_job(testing::tiny_slope_scenario(), kScenarioJson, dir_ / "not-a-folder", {},
                       CancelToken{}),
               std::exception);
}

}  // namespace
}  // namespace slopesph::results
