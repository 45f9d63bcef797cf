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
  if (!(w_max > 0.0) || !std::isfinite(w_max)) w_max = max_lattice_frequency(s);  // no estimate
  const double h = s.discretization.particle_spacing * s.discretization.smoothing_length_ratio;
  double dt = s.time_integration.cfl * h / (fastest_p_wave_speed(s) + max_speed);
  if (rayleigh_active && s.damping.beta > 0.0) {
    const double xi = s.damping.beta * w_max / 2.0;
    // 0.8: margin for w_max, an estimate (the lattice bound, or a power iteration that converges
    // from below and is repeated only every few thousand steps while the particles move).
    const double damped_limit = 0.8 * (2.0 / w_max) * (std::sqrt(1.0 + xi * xi) - xi);
    dt = std::min(dt, damped_limit);
  }
  return dt;  // s
}

}  // namespace slopesph
