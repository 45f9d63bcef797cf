// validation.md section 3: a uniform elastic layer on a rigid base shaken at its fundamental
// frequency. In steady state the surface / base acceleration ratio of mode 1 is about 2 / (pi xi)
// (Kramer 1996, ch. 7), with xi the Rayleigh damping ratio at f1 (section 4).
#include <gtest/gtest.h>

#include "tests/verification/layer.h"
#include "tests/verification/report.h"

namespace slopesph::testing {
namespace {

// Steady-state amplitude ratio |surface absolute acceleration| / |base acceleration| at f_hz.
double steady_state_amplification(const RayleighDamping& damping, double f_hz) {
  const double omega = 2.0 * kPi * f_hz, amplitude = 0.1;  // m/s^2: small, elastic
  auto base = [&](double t) { return amplitude * std::sin(omega * t); };
  auto absolute_acceleration = [](const SimulationImpl& sim, std::size_t i, double a_g) {
    return sim.particles().acceleration[i].x() + a_g;  // base frame -> absolute
  };
  // Build-up time constant 1 / (xi w1) = 0.89 s at 5 %: after 6.3 s the transient is below
  // 0.1 %; the amplitude is read over the last 1.5 s (over 5 cycles).
  const double duration = 7.8;
  const Trace tr =
      run_layer(elastic_layer(damping), duration, base, nullptr, absolute_acceleration);
  double high = -INFINITY, low = INFINITY;
  for (std::size_t k = 0; k < tr.time.size(); ++k) {
    if (tr.time[k] < duration - 1.5) continue;
    high = std::max(high, tr.value[k]);
    low = std::min(low, tr.value[k]);
  }
  return 0.5 * (high - low) / amplitude;
}

TEST(SiteResponse, ModeOnePeakIsTwoOverPiXi) {
  const double f1 = layer_fundamental_hz();
  // 5 % at f1 and 5 f1, as a user would specify it (validation.md section 4 example pattern).
  const RayleighDamping damping = rayleigh_from_ratio(0.05, f1, 5.0 * f1);
  const double xi1 = rayleigh_ratio(damping, 2.0 * kPi * f1);
  ASSERT_NEAR(xi1, 0.05, 1e-12);
  // The lattice layer resonates 2.9 % below Vs / 4H at this spacing (layer_modes_test): drive it at
  // the frequency it really has, and take xi there, so the check is of the amplification itself.
  const double resonance_hz = vibrate_in_mode_one({0.0, 0.0}, 1.5).frequency_hz;
  const double xi = rayleigh_ratio(damping, 2.0 * kPi * resonance_hz);
  const double peak = steady_state_amplification(damping, resonance_hz);
  // validation.md section 3: mode-1 peak within about 10 % of 2 / (pi xi) (12.73 at 5 %).
  expect_relative("layer mode-1 amplification", peak, 2.0 / (kPi * xi), 0.10);
}

}  // namespace
}  // namespace slopesph::testing
