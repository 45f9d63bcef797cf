#include "solver/ground_motion.h"

#include <algorithm>
#include <cmath>

namespace slopesph {

double shaking_duration(const GroundMotion& m) {
  switch (m.type) {
    case GroundMotion::Type::none:
    case GroundMotion::Type::sine:
      return m.duration;
    case GroundMotion::Type::record:
      return m.acceleration.empty() ? 0.0
                                    : m.time_step * static_cast<double>(m.acceleration.size() - 1);
  }
  return 0.0;
}

namespace {

// Linear ramp in over [0, ramp] and out over [duration - ramp, duration].
double sine_envelope(const GroundMotion& m, double t) {
  if (t < 0.0 || t > m.duration) return 0.0;
  if (m.ramp <= 0.0) return 1.0;
  return std::clamp(std::min(t, m.duration - t) / m.ramp, 0.0, 1.0);
}

double interpolate_record(const GroundMotion& m, double t) {
  if (m.acceleration.empty() || t < 0.0 || t > shaking_duration(m)) return 0.0;
  const double position = t / m.time_step;
  const auto index = static_cast<std::size_t>(std::floor(position));
  if (index + 1 >= m.acceleration.size()) return m.acceleration.back();
  const double w = position - static_cast<double>(index);
  return (1.0 - w) * m.acceleration[index] + w * m.acceleration[index + 1];
}

}  // namespace

double ramped_gravity(const GravityLoading& loading, double t) {
  if (loading.duration <= 0.0 || t >= loading.duration) return loading.gravity;
  return loading.gravity * std::sin(0.5 * kPi * t / loading.duration);
}

double base_acceleration(const GroundMotion& m, double t) {
  switch (m.type) {
    case GroundMotion::Type::none:
      return 0.0;
    case GroundMotion::Type::sine:
      return m.amplitude * sine_envelope(m, t) * std::sin(2.0 * kPi * m.frequency * t);
    case GroundMotion::Type::record:
      return interpolate_record(m, t);
  }
  return 0.0;
}

}  // namespace slopesph
