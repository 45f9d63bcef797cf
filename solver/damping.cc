#include "solver/damping.h"

#include <algorithm>
#include <cmath>

#include "solver/materials.h"

namespace slopesph {

RayleighDamping rayleigh_from_ratio(double ratio, double f1_hz, double f2_hz) {
  const double w1 = 2.0 * kPi * f1_hz, w2 = 2.0 * kPi * f2_hz;
  return {2.0 * ratio * w1 * w2 / (w1 + w2), 2.0 * ratio / (w1 + w2)};
}

double rayleigh_ratio(const RayleighDamping& d, double omega) {
  return d.alpha / (2.0 * omega) + d.beta * omega / 2.0;
}

double max_lattice_frequency(const Scenario& s) {
  return 2.0 * fastest_p_wave_speed(s) / s.discretization.particle_spacing;  // rad/s
}

double stable_time_step(const Scenario& s, double max_speed, bool rayleigh_active) {
  return stable_time_step(s, max_speed, rayleigh_active, max_lattice_frequency(s));
}

double stable_time_step(const Scenario& s, double max_speed, bool rayleigh_active, double w_max) {
  return stable_time_step(s, max_speed, rayleigh_active, w_max, w_max);
}

double stable_time_step(const Scenario& s, double max_speed, bool rayleigh_active,
                        double w_elastic, double w_damping) {
  const double bound = max_lattice_frequency(s);  // no estimate: the lattice bound
  if (!(w_elastic > 0.0) || !std::isfinite(w_elastic)) w_elastic = bound;
  if (!(w_damping > 0.0) || !std::isfinite(w_damping)) w_damping = bound;
  const double h = s.discretization.particle_spacing * s.discretization.smoothing_length_ratio;
  double dt = s.time_integration.cfl * h / (fastest_p_wave_speed(s) + max_speed);
  if (rayleigh_active && s.damping.beta > 0.0) {
    // The positive root of w_e^2 dt^2 + 2 c dt - 4 = 0, c = beta w_d^2, written without the
    // cancellation of -c + sqrt(c^2 + 4 w_e^2): 4 / (c + sqrt(c^2 + 4 w_e^2)). With w_d = w_e = w
    // it is (2 / w)(sqrt(1 + xi^2) - xi), xi = beta w / 2.
    const double c = s.damping.beta * w_damping * w_damping;
    // 0.8: margin for the frequencies, estimates (the lattice bound, or power iterations that
    // converge from below and are repeated only every few thousand steps while the particles move).
    const double damped_limit =
        0.8 * 4.0 / (c + std::sqrt(c * c + 4.0 * w_elastic * w_elastic));
    dt = std::min(dt, damped_limit);
  }
  return dt;  // s
}

}  // namespace slopesph
