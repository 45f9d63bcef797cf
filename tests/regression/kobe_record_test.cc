// Issue requirement: the real JMA Kobe 1995 record (examples/kobe-1995.json, NS component) runs
// through the solver. Coarse (4 m) and the first 6 s of the record (the strong-motion onset), so
// it stays short: the check is that a real, irregular record drives the slope without instability
// and moves it, and that the input motion the solver applies is the record's.
#include <gtest/gtest.h>

#include <fstream>

#include "api/scenario_json.h"
#include "solver/ground_motion.h"
#include "solver/simulation_impl.h"

namespace slopesph::testing {
namespace {

nlohmann::json kobe_document() {
  std::ifstream in(std::string(SLOPESPH_SOURCE_DIR) + "/examples/kobe-1995.json");
  return nlohmann::json::parse(in);
}

// Records the largest input acceleration the solver reports and the crest's largest motion.
class Peaks : public Observer {
 public:
  void on_sample(const Sample& s) override {
    input_peak = std::max(input_peak, std::abs(s.input_acceleration));
    if (!s.monitors.empty())
      crest_speed_peak = std::max(crest_speed_peak, s.monitors[0].velocity.norm());
  }
  double input_peak = 0.0, crest_speed_peak = 0.0;
};

TEST(KobeRecord, RealRecordDrivesTheSlope) {
  nlohmann::json doc = kobe_document();
  const api::ParsedScenario full = api::parse_scenario(doc);
  ASSERT_TRUE(full.scenario) << api::errors_to_json(full.errors).dump();
  const std::vector<double>& record = full.scenario->ground_motion.acceleration;
  ASSERT_GT(record.size(), 1000u);  // the example carries the real series, not a stub

  Scenario s = *full.scenario;
  s.discretization.particle_spacing = 4.0;
  s.gravity_loading.duration = 2.0;
  const auto kept = static_cast<std::size_t>(6.0 / s.ground_motion.time_step) + 1;
  s.ground_motion.acceleration.resize(std::min(kept, record.size()));
  double record_peak = 0.0;
  for (double a : s.ground_motion.acceleration) record_peak = std::max(record_peak, std::abs(a));
  s.output.monitors = {{"crest", {72.0, 50.0}}};

  SimulationImpl sim(s, {1});
  Peaks peaks;
  const Summary summary = sim.run(peaks, CancelToken{});  // throws on numerical instability
  // Samples every 0.01 s between record points 0.02 s apart: linear interpolation reaches the
  // record's peak sample exactly when a sample falls on it, and never exceeds it.
  EXPECT_LE(peaks.input_peak, record_peak * (1.0 + 1e-12));
  EXPECT_GE(peaks.input_peak, 0.95 * record_peak);  // within 5 %: one sample per half record step
  EXPECT_GT(record_peak, 1.0);                      // m/s^2: the strong-motion part is included
  EXPECT_GT(peaks.crest_speed_peak, 0.01);          // m/s: the slope responds
  EXPECT_GT(summary.simulated_time, 5.9);
}

}  // namespace
}  // namespace slopesph::testing
