// validation.md section 5: the Newmark (1965) rigid block against closed forms. The integrator is
// exact for piecewise-linear input, so a rectangular pulse (two jumps) must match to round-off and a
// sine, sampled, to its interpolation error, which falls as dt^2.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "newmark/sliding_block.h"
#include "tests/verification/report.h"

namespace slopesph::newmark {
namespace {

// Rectangular pulse of A g for t0 then rest: breakpoints (0, A g), (t0, A g), (t0, 0).
AccelerationHistory rectangular_pulse(double amplitude_g, double duration_s, double g) {
  return AccelerationHistory{{0.0, duration_s, duration_s}, {amplitude_g * g, amplitude_g * g, 0.0}};
}

// Newmark's closed form (validation.md section 5): during the pulse v grows at (A - N) g to
// (A - N) g t0, then falls at N g to 0, so u = (A - N) g t0^2 / 2 + ((A - N) g t0)^2 / (2 N g)
// = V^2 / (2 g N) (1 - N / A) with V = A g t0.
double pulse_closed_form(double amplitude_g, double duration_s, double yield, double g) {
  const double v = amplitude_g * g * duration_s;
  return v * v / (2.0 * g * yield) * (1.0 - yield / amplitude_g);
}

TEST(NewmarkPulse, MatchesTheClosedFormToRoundOff) {
  const double g = 9.80665;
  const NewmarkResult result =
      integrate_sliding_block(rectangular_pulse(0.5, 0.2, g), SlidingBlock{0.1, g});
  // Three exact polynomial steps (pulse, then the rest's deceleration): only round-off differs.
  testing::expect_relative("Newmark rectangular pulse, A 0.5, t0 0.2 s, N 0.1",
                           result.permanent_displacement_m, pulse_closed_form(0.5, 0.2, 0.1, g),
                           1e-12);
  ASSERT_EQ(result.episodes.size(), 1u);
  EXPECT_DOUBLE_EQ(result.sliding_start_s, 0.0);
  // It stops (A - N) t0 / N = 0.8 s after the pulse ends, at 1.0 s; peak v = 0.4 g * 0.2 s.
  EXPECT_NEAR(result.episodes[0].end_s, 1.0, 1e-12);
  EXPECT_NEAR(result.episodes[0].peak_velocity_m_s, 0.08 * g, 1e-12);
}

TEST(NewmarkPulse, GivesValidationMdsFigureWithItsGravity) {
  // validation.md prints 0.3924 m, four figures computed with g = 9.81 m/s^2: the last digit's
  // half-unit is the tolerance.
  const NewmarkResult result =
      integrate_sliding_block(rectangular_pulse(0.5, 0.2, 9.81), SlidingBlock{0.1, 9.81});
  EXPECT_NEAR(result.permanent_displacement_m, 0.3924, 0.5e-4);
}

// One cycle of a(t) = A g sin(omega t), 0 <= t <= 2 pi / omega, then rest; yield N g, N < A.
// Derivation, with theta = omega t:
//   starts where sin(theta1) = N / A, theta1 = asin(N / A) (a rises through N g);
//   (N1): v(theta) = (g / omega) [A (cos theta1 - cos theta) - N (theta - theta1)];
//   stops at the first theta2 > theta1 where v = 0: F(theta2) = A (cos theta1 - cos theta2) -
//   N (theta2 - theta1) = 0. v rises while a > N g (to pi - theta1) and at pi is still
//   (g / omega) [A (cos theta1 + 1) - N (pi - theta1)] > 0, after which it only falls, so the
//   root is the one sign change of F on (pi, 2 pi): the cycle's negative half stops the block
//   before the rest;
//   (N3): u = (g / omega^2) [A (cos theta1 (theta2 - theta1) - (sin theta2 - sin theta1))
//              - N (theta2 - theta1)^2 / 2].
// By hand for A = 0.5, N = 0.1, 1 Hz: theta1 = 0.201358, cos theta1 = 0.979796; the root
// theta2 = 4.777085 (t2 = 0.760297 s; F(4.5) = +0.165, F(5) = -0.132); u = 0.445572 m; the peak
// velocity, where a falls through N g at theta = pi - theta1, is 1.101765 m/s.
struct SineCycle {
  double amplitude_g = 0.5, yield = 0.1, frequency_hz = 1.0, g = 9.80665;
  double omega() const { return 2.0 * M_PI * frequency_hz; }
  double theta1() const { return std::asin(yield / amplitude_g); }
  // v(theta) in units of g / omega.
  double scaled_velocity(double theta) const {
    return amplitude_g * (std::cos(theta1()) - std::cos(theta)) - yield * (theta - theta1());
  }
  double theta2() const {  // bisection on (pi, 2 pi), where v changes sign once
    double low = M_PI, high = 2.0 * M_PI;
    for (int i = 0; i < 200; ++i) {
      const double middle = 0.5 * (low + high);
      (scaled_velocity(middle) > 0.0 ? low : high) = middle;
    }
    return 0.5 * (low + high);
  }
  double displacement() const {
    const double t1 = theta1(), t2 = theta2();
    const double bracket = amplitude_g * (std::cos(t1) * (t2 - t1) - (std::sin(t2) - std::sin(t1))) -
                           yield * (t2 - t1) * (t2 - t1) / 2.0;
    return g / (omega() * omega()) * bracket;
  }
  AccelerationHistory sampled(int samples) const {
    std::vector<double> a(static_cast<std::size_t>(samples) + 1);
    const double step = 1.0 / (frequency_hz * samples);
    for (std::size_t i = 0; i < a.size(); ++i) {
      a[i] = amplitude_g * g * std::sin(omega() * step * static_cast<double>(i));
    }
    return uniform_history(step, a);
  }
  NewmarkResult integrated(int samples) const {
    return integrate_sliding_block(sampled(samples), SlidingBlock{yield, g});
  }
};

TEST(NewmarkSine, ClosedFormAgreesWithTheHandCalculation) {
  const SineCycle cycle;
  // The hand figures above, to their last printed digit.
  EXPECT_NEAR(cycle.theta2(), 4.777085, 1e-6);
  EXPECT_NEAR(cycle.displacement(), 0.445572, 1e-6);
}

TEST(NewmarkSine, OneCycleMatchesTheClosedForm) {
  const SineCycle cycle;
  const NewmarkResult result = cycle.integrated(10000);
  // Linear interpolation at 10^4 samples a period errs by (omega dt)^2 / 8 = 5e-8 of A g; the
  // displacement, an integral of it, to about that: 1e-6 leaves a factor 20.
  testing::expect_relative("Newmark one sine cycle, A 0.5, N 0.1, 1 Hz",
                           result.permanent_displacement_m, cycle.displacement(), 1e-6);
  ASSERT_EQ(result.episodes.size(), 1u);
  EXPECT_NEAR(result.sliding_start_s, cycle.theta1() / cycle.omega(), 1e-6);
  EXPECT_NEAR(result.episodes[0].end_s, cycle.theta2() / cycle.omega(), 1e-6);
  EXPECT_NEAR(result.episodes[0].peak_velocity_m_s, 1.101765, 1e-5);
}

TEST(NewmarkSine, RefiningTheStepConvergesAtSecondOrder) {
  const SineCycle cycle;
  const double exact = cycle.displacement();
  std::vector<double> errors;
  for (const int samples : {50, 100, 200, 400}) {
    errors.push_back(std::abs(cycle.integrated(samples).permanent_displacement_m - exact));
  }
  for (std::size_t i = 1; i < errors.size(); ++i) {
    // Halving dt quarters a second-order error; 3 allows the start and stop's own O(dt^2) terms.
    EXPECT_GT(errors[i - 1] / errors[i], 3.0) << "from " << 50 * (1 << (i - 1)) << " samples";
  }
}

TEST(NewmarkExactness, SplittingStraightPiecesChangesNothing) {
  // The same piecewise-linear motion with a breakpoint added inside each piece (on its line):
  // an exact integrator gives the same displacement to round-off.
  const SineCycle cycle;
  const AccelerationHistory coarse = cycle.sampled(40);
  AccelerationHistory fine;
  for (std::size_t i = 0; i < coarse.time_s.size(); ++i) {
    if (i > 0) {
      const double w = 0.37;  // anywhere on the piece
      fine.time_s.push_back((1.0 - w) * coarse.time_s[i - 1] + w * coarse.time_s[i]);
      fine.acceleration_m_s2.push_back((1.0 - w) * coarse.acceleration_m_s2[i - 1] +
                                       w * coarse.acceleration_m_s2[i]);
    }
    fine.time_s.push_back(coarse.time_s[i]);
    fine.acceleration_m_s2.push_back(coarse.acceleration_m_s2[i]);
  }
  const SlidingBlock block{cycle.yield, cycle.g};
  EXPECT_NEAR(integrate_sliding_block(fine, block).permanent_displacement_m,
              integrate_sliding_block(coarse, block).permanent_displacement_m, 1e-13);
}

}  // namespace
}  // namespace slopesph::newmark
