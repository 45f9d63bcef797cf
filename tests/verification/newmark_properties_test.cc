// Properties of the Newmark (1965) block that any correct integration has (validation.md section
// 5), on the scenario's own motions: no slide below k_y g, more with amplitude, less with k_y, one
// direction only; and the JMA Kobe 1995 record against Jibson (2007) eq. 6 as a plausibility band.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "newmark/empirical.h"
#include "newmark/scenario_motion.h"
#include "newmark/sliding_block.h"
#include "solver/ground_motion.h"

namespace slopesph::newmark {
namespace {

constexpr double kDefaultSlopeYield = 0.33;  // validation.md section 9, the default slope's k_y

Scenario seed_sine(double amplitude_gal) {
  Scenario scenario;  // 1.2 Hz, 20 s, 2 s ramps: seed Figure 5
  scenario.ground_motion.type = GroundMotion::Type::sine;
  scenario.ground_motion.amplitude = 0.01 * amplitude_gal;
  return scenario;
}

TEST(NewmarkProperties, NoDisplacementBelowTheYieldAcceleration) {
  // 300 gal = 0.306 g never reaches 0.33 g: the block never moves, exactly.
  const NewmarkResult result = scenario_sliding_block(seed_sine(300.0), kDefaultSlopeYield);
  EXPECT_EQ(result.permanent_displacement_m, 0.0);
  EXPECT_FALSE(result.slid);
  EXPECT_TRUE(result.episodes.empty());
}

TEST(NewmarkProperties, GrowsWithAmplitude) {
  // The seed's 400, 500, 600 gal all exceed 0.33 g (validation.md section 9).
  double previous = 0.0;
  for (const double gal : {400.0, 500.0, 600.0}) {
    const double u = scenario_sliding_block(seed_sine(gal), kDefaultSlopeYield).permanent_displacement_m;
    EXPECT_GT(u, previous) << gal << " gal";
    previous = u;
  }
}

TEST(NewmarkProperties, FallsWithTheYieldCoefficient) {
  const Scenario scenario = seed_sine(600.0);
  double previous = INFINITY;
  for (const double ky : {0.1, 0.2, 0.33, 0.5}) {
    const double u = scenario_sliding_block(scenario, ky).permanent_displacement_m;
    EXPECT_LT(u, previous) << "k_y " << ky;
    EXPECT_GT(u, 0.0) << "k_y " << ky;  // 0.61 g exceeds all four
    previous = u;
  }
}

TEST(NewmarkProperties, SlidesOneWayOnly) {
  const NewmarkResult result = scenario_sliding_block(seed_sine(600.0), kDefaultSlopeYield);
  ASSERT_GT(result.episodes.size(), 1u);  // one slide per cycle above k_y g
  for (std::size_t i = 0; i < result.time_s.size(); ++i) {
    EXPECT_GE(result.relative_velocity_m_s[i], 0.0) << "t " << result.time_s[i];
    if (i > 0) {
      EXPECT_GE(result.relative_displacement_m[i], result.relative_displacement_m[i - 1]);
    }
  }
  EXPECT_EQ(result.relative_velocity_m_s.back(), 0.0);  // at rest at the end
  // The episodes' displacements add up to the total (1e-12 m: round-off of ~30 sums).
  double sum = 0.0;
  for (const SlidingEpisode& episode : result.episodes) sum += episode.displacement_m;
  EXPECT_NEAR(sum, result.permanent_displacement_m, 1e-12);
}

TEST(NewmarkProperties, AFaceTowardPlusXIsDrivenByTheOppositeMotion) {
  Scenario flipped = seed_sine(600.0);
  flipped.ground_motion.amplitude = -flipped.ground_motion.amplitude;
  const Scenario scenario = seed_sine(600.0);
  // Same samples, negated: identical arithmetic, so bitwise equal.
  EXPECT_EQ(scenario_sliding_block(scenario, kDefaultSlopeYield, Downslope::toward_positive_x)
                .permanent_displacement_m,
            scenario_sliding_block(flipped, kDefaultSlopeYield).permanent_displacement_m);
  // A pulse that only pushes toward -x in the base frame (a_g > 0) moves a face looking -x only.
  const AccelerationHistory push{{0.0, 0.2, 0.2}, {5.0, 5.0, 0.0}};
  EXPECT_GT(integrate_sliding_block(push, SlidingBlock{0.1}).permanent_displacement_m, 0.0);
  AccelerationHistory pull = push;
  for (double& a : pull.acceleration_m_s2) a = -a;
  EXPECT_EQ(integrate_sliding_block(pull, SlidingBlock{0.1}).permanent_displacement_m, 0.0);
}

TEST(NewmarkProperties, SineSamplingHasConverged) {
  // The default 1000 samples a period against 4000: the dt^2 error shrinks 16-fold, so their
  // difference is the default's error. The chord of A sin lies inside it by up to (omega dt)^2 / 8
  // of A = 4.9e-6 A, which is 4.9e-6 A / (A - k_y g) = 1.1e-5 of the excess a - a_y that u
  // integrates (600 gal, k_y 0.33); 2e-5 of u is far below any use beside the SPH result.
  const Scenario scenario = seed_sine(600.0);
  const SlidingBlock block{kDefaultSlopeYield, scenario.gravity_loading.gravity};
  const double u_default =
      integrate_sliding_block(driving_acceleration(scenario.ground_motion, Downslope::toward_negative_x),
                              block).permanent_displacement_m;
  const double u_fine = integrate_sliding_block(
      driving_acceleration(scenario.ground_motion, Downslope::toward_negative_x, 4000), block)
                            .permanent_displacement_m;
  EXPECT_NEAR(u_default / u_fine, 1.0, 2e-5);
}

TEST(NewmarkProperties, RefusesABlockThatCouldNeverStop) {
  const AccelerationHistory history{{0.0, 1.0}, {1.0, 1.0}};
  EXPECT_THROW(integrate_sliding_block(history, SlidingBlock{0.0}), std::invalid_argument);
  EXPECT_THROW(integrate_sliding_block(AccelerationHistory{{1.0, 0.0}, {1.0, 1.0}}, SlidingBlock{0.1}),
               std::invalid_argument);
  EXPECT_THROW(integrate_sliding_block(AccelerationHistory{{0.0}, {1.0, 1.0}}, SlidingBlock{0.1}),
               std::invalid_argument);
}

// examples/kobe-1995.json: the JMA Kobe 1995 NS record in the repository (30 s at 0.02 s).
GroundMotion kobe_record() {
  std::ifstream file(std::string(SLOPESPH_SOURCE_DIR) + "/examples/kobe-1995.json");
  const nlohmann::json motion = nlohmann::json::parse(file).at("ground_motion");
  GroundMotion record;
  record.type = GroundMotion::Type::record;
  record.time_step = motion.at("time_step_s").get<double>();
  for (const double gal : motion.at("acceleration_gal")) record.acceleration.push_back(0.01 * gal);
  return record;
}

TEST(NewmarkRecord, SamplesTheRecordAsTheSolverInterpolatesIt) {
  const GroundMotion record = kobe_record();
  const AccelerationHistory history = driving_acceleration(record, Downslope::toward_negative_x);
  ASSERT_EQ(history.time_s.size(), record.acceleration.size());
  for (std::size_t i = 0; i < record.acceleration.size(); i += 97) {
    // base_acceleration at i dt: the sample itself, up to the interpolation weight's round-off.
    EXPECT_NEAR(history.acceleration_m_s2[i], record.acceleration[i], 1e-12) << i;
  }
}

TEST(NewmarkRecord, KobeLiesInJibson2007sBand) {
  // Jibson (2007) eq. 6 predicts log10 D_n from a_c / PGA with sigma = 0.510: a displacement more
  // than two sigma (a factor 10.5) away from it would point at a wrong integration, not at the
  // record. Kobe, a near-fault pulse, sits above the median (a factor 3 to 5 here).
  const GroundMotion record = kobe_record();
  double pga = 0.0;
  for (const double a : record.acceleration) pga = std::max(pga, std::abs(a));
  Scenario scenario;
  scenario.ground_motion = record;
  for (const double ky : {0.1, 0.2, kDefaultSlopeYield, 0.4}) {
    const double u = scenario_sliding_block(scenario, ky).permanent_displacement_m;
    const double ratio = ky * scenario.gravity_loading.gravity / pga;
    const double log_distance = std::log10(u / jibson_2007_displacement_m(ratio));
    std::printf("[validation] Newmark Kobe NS, k_y %.2f: %.4f m, Jibson 2007 %.4f m, %+.2f sigma\n",
                ky, u, jibson_2007_displacement_m(ratio), log_distance / kJibson2007Sigma);
    EXPECT_LT(std::abs(log_distance), 2.0 * kJibson2007Sigma) << "k_y " << ky;
  }
}

}  // namespace
}  // namespace slopesph::newmark
