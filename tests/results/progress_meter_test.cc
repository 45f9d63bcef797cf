// Rates, time to go and their text, from made-up Progress reports at chosen wall-clock times.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>

#include "server/results/progress_meter.h"

namespace slopesph::results {
namespace {

Progress at(Stage stage, double time, long step) {
  Progress p;
  p.stage = stage;
  p.time = time;
  p.total_time = 10.0;
  p.step = step;
  return p;
}

TEST(ProgressMeter, RatesAreUnknownAtTheFirstReport) {
  ProgressMeter meter;
  const ProgressReading r = meter.update(at(Stage::gravity, 0.0, 0), 100.0);
  EXPECT_EQ(r.steps_per_second, 0.0);
  EXPECT_LT(r.eta, 0.0);
  EXPECT_EQ(format_duration(r.eta), "--");
}

TEST(ProgressMeter, StepRateAndEtaFollowTheWallClock) {
  ProgressMeter meter;
  meter.update(at(Stage::gravity, 1.0, 100), 50.0);
  // 2 s of wall time: 400 steps and 2 simulated seconds; 7 simulated seconds to go.
  const ProgressReading r = meter.update(at(Stage::shaking, 3.0, 500), 52.0);
  EXPECT_DOUBLE_EQ(r.steps_per_second, 200.0);
  EXPECT_DOUBLE_EQ(r.eta, 7.0);
  EXPECT_DOUBLE_EQ(r.fraction, 0.3);
  EXPECT_EQ(r.stage, Stage::shaking);
}

// The time step of a run shrinks as it goes (stiffness damping and a deforming soil): the time to
// go follows the stage's recent rate, not the run's average.
TEST(ProgressMeter, EtaFollowsTheRecentRateOfTheStage) {
  ProgressMeter meter;
  meter.update(at(Stage::gravity, 0.0, 0), 0.0);
  meter.update(at(Stage::gravity, 2.0, 100), 10.0);  // loading: 0.2 simulated s per wall s
  for (int k = 0; k <= 30; ++k)  // shaking at 0.05 simulated s per wall s, to 9.5 s at 160 s
    meter.update(at(Stage::shaking, 2.0 + 0.25 * k, 200 + k), 10.0 + 5.0 * k);
  ProgressReading r;
  for (int k = 1; k <= 6; ++k)  // then at 0.01, to 9.8 s at 190 s
    r = meter.update(at(Stage::shaking, 9.5 + 0.05 * k, 240 + k), 160.0 + 5.0 * k);
  // The last 30 s ran at 0.01: the 0.2 s left take 20 s (the run's mean rate would say 3.9 s).
  EXPECT_NEAR(r.eta, 20.0, 1e-9);
}

TEST(ProgressMeter, DoneHasNothingLeft) {
  ProgressMeter meter;
  meter.update(at(Stage::gravity, 0.0, 0), 0.0);
  const ProgressReading r = meter.update(at(Stage::done, 10.0, 1000), 4.0);
  EXPECT_EQ(r.eta, 0.0);
  EXPECT_DOUBLE_EQ(r.fraction, 1.0);
}

TEST(FormatDuration, PicksTheTwoLargestUnits) {
  EXPECT_EQ(format_duration(0.4), "0s");
  EXPECT_EQ(format_duration(45.0), "45s");
  EXPECT_EQ(format_duration(185.0), "3m05s");
  EXPECT_EQ(format_duration(7620.0), "2h07m");
}

TEST(FormatProgress, BarFillsTheWidthAndShowsTheNumbers) {
  ProgressReading r;
  r.stage = Stage::shaking;
  r.fraction = 0.5;
  r.time = 5.0;
  r.total_time = 10.0;
  r.steps_per_second = 2400.0;
  r.eta = 65.0;
  const std::string bar = format_progress_bar(r, 100);
  EXPECT_EQ(bar.size(), 100u);
  EXPECT_EQ(bar.rfind("shaking [", 0), 0u);
  EXPECT_NE(bar.find(" 50%  t 5.00/10.00 s  2400 steps/s  ETA 1m05s"), std::string::npos);
  const std::size_t open = bar.find('['), close = bar.find(']');
  const std::string inside = bar.substr(open + 1, close - open - 1);
  const auto filled = std::count(inside.begin(), inside.end(), '#');
  const auto empty = std::count(inside.begin(), inside.end(), '-');
  EXPECT_EQ(filled + empty, static_cast<long>(inside.size()));
  EXPECT_LE(std::abs(filled - empty), 1);  // half, to the nearest character
  EXPECT_EQ(format_progress_line(r),
            "shaking  50%  t 5.00/10.00 s  step 0  2400 steps/s  ETA 1m05s");
}

TEST(FormatProgress, NarrowTerminalsKeepAMinimalBar) {
  ProgressReading r;
  const std::string bar = format_progress_bar(r, 20);
  EXPECT_EQ(bar.find(']') - bar.find('[') - 1, 10u);
}

}  // namespace
}  // namespace slopesph::results
