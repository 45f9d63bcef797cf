// Base acceleration: the ramped sine of seed Figure 5 and a recorded series (linear between
// samples). Units are SI here; gal and g become m/s^2 in api/.
#include <cmath>

#include <gtest/gtest.h>

#include "solver/ground_motion.h"

namespace slopesph {
namespace {

GroundMotion seed_sine() {
  GroundMotion m;  // defaults: 1.2 Hz, 600 gal, 20 s, 2 s ramps
  m.type = GroundMotion::Type::sine;
  return m;
}

double sine(const GroundMotion& m, double t) { return std::sin(2.0 * kPi * m.frequency * t); }

TEST(GroundMotion, SeedDefaultsAreSixHundredGal) {
  const GroundMotion m = seed_sine();
  EXPECT_NEAR(m.amplitude, 600.0 * kGal, 1e-15);  // 600 gal = 6 m/s^2, round-off
  EXPECT_NEAR(kGal, 0.01, 0.0);
  EXPECT_EQ(shaking_duration(m), 20.0);
}

TEST(GroundMotion, SineWithLinearRamps) {
  const GroundMotion m = seed_sine();
  // Tolerance: round-off of a product of order 6 m/s^2.
  const double tol = 1e-14;
  for (double t : {0.1, 0.5, 1.3, 1.9}) {  // ramp in: amplitude grows as t / ramp
    EXPECT_NEAR(base_acceleration(m, t), m.amplitude * (t / m.ramp) * sine(m, t), tol) << t;
  }
  for (double t : {2.0, 5.21, 10.0, 17.9, 18.0}) {  // full amplitude
    EXPECT_NEAR(base_acceleration(m, t), m.amplitude * sine(m, t), tol) << t;
  }
  for (double t : {18.4, 19.0, 19.99}) {  // ramp out: (duration - t) / ramp
    EXPECT_NEAR(base_acceleration(m, t), m.amplitude * ((m.duration - t) / m.ramp) * sine(m, t),
                tol)
        << t;
  }
  for (double t : {-0.1, 20.01, 30.0}) EXPECT_EQ(base_acceleration(m, t), 0.0) << t;
  // Continuity at the ramp ends (no jump of the input acceleration).
  EXPECT_NEAR(base_acceleration(m, 2.0 - 1e-9), base_acceleration(m, 2.0 + 1e-9), 1e-7);
  EXPECT_NEAR(base_acceleration(m, 0.0), 0.0, tol);
}

TEST(GroundMotion, SineWithoutRampAndNone) {
  GroundMotion m = seed_sine();
  m.ramp = 0.0;
  EXPECT_NEAR(base_acceleration(m, 0.3), m.amplitude * sine(m, 0.3), 1e-14);
  m.type = GroundMotion::Type::none;
  m.duration = 0.0;
  EXPECT_EQ(base_acceleration(m, 0.3), 0.0);
  EXPECT_EQ(shaking_duration(m), 0.0);
}

TEST(GroundMotion, RecordInterpolatesLinearlyBetweenSamples) {
  GroundMotion m;
  m.type = GroundMotion::Type::record;
  m.time_step = 0.01;
  m.acceleration = {0.0, 1.0, -2.0, 0.5, 3.0};  // m/s^2
  EXPECT_NEAR(shaking_duration(m), 0.04, 1e-17);
  // Tolerance: round-off of t / dt and one linear interpolation.
  const double tol = 1e-12;
  for (std::size_t k = 0; k < m.acceleration.size(); ++k)
    EXPECT_NEAR(base_acceleration(m, 0.01 * static_cast<double>(k)), m.acceleration[k], tol) << k;
  EXPECT_NEAR(base_acceleration(m, 0.005), 0.5, tol);
  EXPECT_NEAR(base_acceleration(m, 0.0125), 1.0 - 0.25 * 3.0, tol);
  EXPECT_NEAR(base_acceleration(m, 0.0375), 0.5 + 0.75 * 2.5, tol);
  EXPECT_EQ(base_acceleration(m, 1.0), 0.0);  // long after the record: the base is still
  EXPECT_EQ(base_acceleration(m, -0.001), 0.0);
}

// For t in (t_end, t_end + dt), floor(t / dt) = n - 1 as at the last sample: the record must
// still read 0 there, or a record whose last sample is not zero keeps shaking one step longer.
TEST(GroundMotion, RecordIsStillRightAfterItsEnd) {
  GroundMotion m;
  m.type = GroundMotion::Type::record;
  m.time_step = 0.01;
  m.acceleration = {0.0, 1.0, -2.0, 0.5, 3.0};  // m/s^2, ends at 0.04 s
  EXPECT_EQ(base_acceleration(m, 0.0401), 0.0);
  EXPECT_EQ(base_acceleration(m, 0.0499), 0.0);
}

TEST(GroundMotion, RecordInUnitsOfGravity) {
  // A record given in g becomes m/s^2 by kStandardGravity before it reaches the solver.
  GroundMotion m;
  m.type = GroundMotion::Type::record;
  m.time_step = 0.02;
  for (double g : {0.0, 0.1, 0.3, -0.2}) m.acceleration.push_back(g * kStandardGravity);
  EXPECT_NEAR(base_acceleration(m, 0.03), 0.2 * kStandardGravity, 1e-12);  // midway 0.1..0.3 g
}

TEST(GroundMotion, EmptyRecordIsStill) {
  GroundMotion m;
  m.type = GroundMotion::Type::record;
  EXPECT_EQ(shaking_duration(m), 0.0);
  EXPECT_EQ(base_acceleration(m, 0.0), 0.0);
}

// validation.md section 8: the seed's printed a(t) = g sin(2 pi t / T) would turn negative after
// T / 2; the quarter-sine reading rises monotonically from 0 to g at T and stays there.
TEST(GravityLoading, QuarterSineRampReachesGAtTheEndOfLoading) {
  GravityLoading loading;  // T = 5 s
  const double g = loading.gravity;
  EXPECT_EQ(ramped_gravity(loading, 0.0), 0.0);
  EXPECT_NEAR(ramped_gravity(loading, 2.5), g * std::sqrt(0.5), 1e-12);  // sin(pi / 4)
  EXPECT_NEAR(ramped_gravity(loading, 5.0 - 1e-9), g, 1e-9);             // continuous at T
  EXPECT_EQ(ramped_gravity(loading, 5.0), g);
  EXPECT_EQ(ramped_gravity(loading, 30.0), g);
  double previous = -1.0;
  for (double t = 0.0; t <= 5.0; t += 0.01) {
    EXPECT_GT(ramped_gravity(loading, t), previous) << "t = " << t;
    previous = ramped_gravity(loading, t);
  }
  loading.duration = 0.0;  // no ramp: full gravity at once
  EXPECT_EQ(ramped_gravity(loading, 0.0), g);
}

}  // namespace
}  // namespace slopesph
