// A uniform elastic layer on the rigid base (validation.md sections 3-4): a periodic column, so
// that it behaves as laterally infinite level ground carrying vertically propagating SH waves.
#pragma once

#include <cmath>
#include <functional>
#include <vector>

#include "solver/damping.h"
#include "solver/elasticity.h"
#include "tests/verification/column.h"

namespace slopesph::testing {

constexpr double kLayerHeight = 20.0;  // m; seed soil: f1 = Vs / 4H = 3.588 Hz

// Default 1 m spacing: 20 particles per height, 80 per wavelength of mode 1, and a step and highest
// lattice frequency that keep the stiffness-damped cases short. 4 spacings wide: wider than the
// 2.4 spacings of kernel support, so no particle sees its own periodic image.
inline Scenario elastic_layer(const RayleighDamping& damping, double spacing = 1.0) {
  Scenario s = elastic_column({4.0 * spacing, kLayerHeight, spacing});
  s.discretization.side_boundary = SideBoundary::periodic;
  s.damping = damping;
  return s;
}

inline double layer_fundamental_hz() {
  return shear_wave_speed(Material{}) / (4.0 * kLayerHeight);  // validation.md section 3
}

// Surface displacement (x) of the top particle of one lattice column, sampled every step.
struct Trace {
  std::vector<double> time, value;
};

// Runs the layer for `duration` with horizontal base acceleration a_g(t) (may be zero) and
// Rayleigh damping on; `on_start` may set initial velocities. Returns the surface trace of the
// quantity picked by `probe` (particle index, simulation, base acceleration at that time).
using Probe = std::function<double(const SimulationImpl&, std::size_t, double)>;
// `elastic_base`: the base's stress follows its own strain (a shaking run's, boundaries.h) rather
// than the soil's by extrapolation (gravity loading's).
inline Trace run_layer(const Scenario& s, double duration,
                       const std::function<double(double)>& base_acceleration,
                       const std::function<void(Particles&)>& on_start, const Probe& probe,
                       bool elastic_base = false) {
  SimulationImpl sim(s, {1});  // tiny: one thread avoids barrier overhead
  if (on_start) on_start(sim.particles());
  const std::vector<std::size_t> column =
      lattice_column(sim.particles(), 0.5 * s.geometry.vertices[1].x());
  const std::size_t top = column.back();
  auto forcing_at = [&](double t) {
    return Forcing{Vec2(-base_acceleration(t), 0.0), 0.0, true, elastic_base};  // base frame
  };
  sim.measure_highest_frequency(300);  // the step a run takes (simulation_run.cc)
  const double dt = sim.stable_step(true);
  sim.evaluate(dt, forcing_at(0.0));
  Trace trace;
  for (double t = 0.0; t < duration;) {
    sim.step(dt, forcing_at(t + dt));
    t += dt;
    trace.time.push_back(t);
    trace.value.push_back(probe(sim, top, base_acceleration(t)));
  }
  return trace;
}

// Times where the trace crosses zero upwards, by linear interpolation.
inline std::vector<double> upward_crossings(const Trace& tr) {
  std::vector<double> out;
  for (std::size_t k = 1; k < tr.value.size(); ++k) {
    const double a = tr.value[k - 1], b = tr.value[k];
    if (a < 0.0 && b >= 0.0)
      out.push_back(tr.time[k - 1] + (tr.time[k] - tr.time[k - 1]) * (-a) / (b - a));
  }
  return out;
}

// Successive positive peak values (one per cycle, between upward and downward crossings).
inline std::vector<double> positive_peaks(const Trace& tr) {
  std::vector<double> peaks;
  double best = 0.0;
  bool inside = false;
  for (double v : tr.value) {
    if (v > 0.0) {
      best = inside ? std::max(best, v) : v;
      inside = true;
    } else if (inside) {
      peaks.push_back(best);
      inside = false;
    }
  }
  return peaks;
}

// Starts the layer in its first mode v_x(y) = V0 sin(pi y / 2H) and lets it vibrate freely.
struct FreeVibration {
  double frequency_hz = 0.0;
  double damping_ratio = 0.0;  // from the mean logarithmic decrement of successive peaks
};

inline FreeVibration vibrate_in_mode_one(const RayleighDamping& damping, double duration,
                                         double spacing = 1.0) {
  const Scenario s = elastic_layer(damping, spacing);
  auto start_in_mode_one = [](Particles& p) {
    for (std::size_t i = 0; i < p.soil; ++i)
      p.velocity[i] = Vec2(0.01 * std::sin(kPi * p.position[i].y() / (2.0 * kLayerHeight)), 0.0);
  };
  auto displacement = [](const SimulationImpl& sim, std::size_t i, double) {
    return sim.particles().displacement[i].x();
  };
  // The layer starts at u = 0 moving right: shift by a quarter period so cycles are whole.
  const Trace tr = run_layer(
      s, duration, [](double) { return 0.0; }, start_in_mode_one, displacement);
  const std::vector<double> up = upward_crossings(tr);
  const std::vector<double> peaks = positive_peaks(tr);
  FreeVibration out;
  if (up.size() >= 2)
    out.frequency_hz = static_cast<double>(up.size() - 1) / (up.back() - up.front());
  if (peaks.size() >= 2) {
    const double cycles = static_cast<double>(peaks.size() - 1);
    const double decrement = std::log(peaks.front() / peaks.back()) / cycles;
    out.damping_ratio = decrement / std::sqrt(4.0 * kPi * kPi + decrement * decrement);
  }
  return out;
}

}  // namespace slopesph::testing
