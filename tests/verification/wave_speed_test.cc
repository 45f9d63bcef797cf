// validation.md section 2: plane-strain wave speeds. A smooth base pulse sent up a laterally
// infinite column (periodic sides) must arrive at Vs = sqrt(G / rho) (horizontal pulse) and
// Vp = sqrt(M / rho), M = E (1 - nu) / ((1 + nu)(1 - 2 nu)) (vertical pulse). Seed soil:
// Vs = 287.1 m/s, Vp = 1137.7 m/s; plane-stress constants would give Vp = 555.6 m/s.
#include <gtest/gtest.h>

#include "solver/elasticity.h"
#include "tests/verification/column.h"
#include "tests/verification/report.h"

namespace slopesph::testing {
namespace {

struct Peak {
  double time = 0.0, value = -INFINITY;
};

// Time at which the absolute velocity component of each receiver peaks, refined by a parabola
// through the three samples around the largest one.
class PeakTracker {
 public:
  void add(double t, double v) { samples_.push_back({t, v}); }
  double peak_time() const {
    std::size_t best = 0;
    for (std::size_t k = 1; k < samples_.size(); ++k)
      if (samples_[k].value > samples_[best].value) best = k;
    if (best == 0 || best + 1 >= samples_.size()) return samples_[best].time;
    const Peak &a = samples_[best - 1], &b = samples_[best], &c = samples_[best + 1];
    const double denom = a.value - 2.0 * b.value + c.value;
    if (denom == 0.0) return b.time;
    return b.time + 0.5 * (a.value - c.value) / denom * (c.time - b.time);
  }

 private:
  std::vector<Peak> samples_;
};

// Sends a sin^2 base pulse along `direction` (0: x, S wave; 1: y, P wave) and returns the speed
// from the peak arrival times at two heights.
double measured_speed(int direction, double pulse_duration, double end_time) {
  ColumnSpec spec{2.0, 60.0, 0.5};
  Scenario s = elastic_column(spec);
  s.discretization.side_boundary = SideBoundary::periodic;
  SimulationImpl sim(s, {2});
  const std::vector<std::size_t> column = lattice_column(sim.particles(), 1.0);
  const std::size_t low = column[30], high = column[90];  // y = 15.25 m and 45.25 m
  const double distance = sim.particles().position[high].y() - sim.particles().position[low].y();
  PeakTracker at_low, at_high;
  const double amplitude = 1.0;  // m/s^2
  double t = 0.0, base_velocity = 0.0;
  auto forcing_at = [&](double time) {
    Vec2 body = Vec2::Zero();
    body[direction] = -sine_squared_pulse(time, pulse_duration, amplitude);  // base frame
    return Forcing{body, 0.0, false};
  };
  const double dt = sim.stable_step(false);
  sim.evaluate(dt, forcing_at(0.0));
  while (t < end_time) {
    // Base velocity at t + dt by the trapezoidal rule; absolute = relative + base.
    base_velocity += 0.5 * dt *
                     (sine_squared_pulse(t, pulse_duration, amplitude) +
                      sine_squared_pulse(t + dt, pulse_duration, amplitude));
    sim.step(dt, forcing_at(t + dt));
    t += dt;
    const Particles& p = sim.particles();
    at_low.add(t, p.velocity[low][direction] + base_velocity);
    at_high.add(t, p.velocity[high][direction] + base_velocity);
  }
  return distance / (at_high.peak_time() - at_low.peak_time());
}

TEST(WaveSpeed, ShearWaveArrivesAtVs) {
  const Material seed;
  const double vs = shear_wave_speed(seed);
  ASSERT_NEAR(vs, 287.1, 0.1);  // validation.md section 2
  // Pulse of 0.04 s: wavelength 11.5 m = 23 spacings, long enough to travel undispersed; stop at
  // 0.22 s, before the reflection from the free top returns to the upper receiver.
  const double speed = measured_speed(0, 0.04, 0.22);
  expect_relative("S-wave speed (m/s)", speed, vs, 0.03);  // validation.md section 2: about 3 %
}

TEST(WaveSpeed, CompressionWaveArrivesAtPlaneStrainVp) {
  const Material seed;
  const double vp = p_wave_speed(seed);
  ASSERT_NEAR(vp, 1137.7, 0.5);                         // validation.md section 2
  const double speed = measured_speed(1, 0.015, 0.06);  // wavelength 17 m; reflection after 0.066 s
  expect_relative("P-wave speed (m/s)", speed, vp, 0.03);  // validation.md section 2: about 3 %
}

}  // namespace
}  // namespace slopesph::testing
