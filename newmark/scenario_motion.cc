#include "newmark/scenario_motion.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "solver/ground_motion.h"

namespace slopesph::newmark {

namespace {

std::vector<double> record_times(const GroundMotion& motion) {
  std::vector<double> times(motion.acceleration.size());
  for (std::size_t i = 0; i < times.size(); ++i) {
    times[i] = motion.time_step * static_cast<double>(i);
  }
  return times;
}

// A uniform grid over [0, duration] and the ramp's corners (ramp, duration - ramp), sorted.
std::vector<double> sine_times(const GroundMotion& motion, int samples_per_period) {
  const double duration = motion.duration;
  const double wanted_step = 1.0 / (motion.frequency * samples_per_period);
  const auto steps = static_cast<std::size_t>(std::max(1.0, std::ceil(duration / wanted_step)));
  std::vector<double> times;
  times.reserve(steps + 3);
  for (std::size_t i = 0; i <= steps; ++i) {
    times.push_back(duration * static_cast<double>(i) / static_cast<double>(steps));
  }
  for (const double corner : {motion.ramp, duration - motion.ramp}) {
    if (corner > 0.0 && corner < duration) times.push_back(corner);
  }
  std::sort(times.begin(), times.end());
  return times;
}

std::vector<double> sample_times(const GroundMotion& motion, int samples_per_period) {
  switch (motion.type) {
    case GroundMotion::Type::none:
      return {};
    case GroundMotion::Type::sine:
      if (motion.duration <= 0.0 || motion.frequency <= 0.0) return {};
      return sine_times(motion, samples_per_period);
    case GroundMotion::Type::record:
      return record_times(motion);
  }
  return {};
}

}  // namespace

AccelerationHistory driving_acceleration(const GroundMotion& motion, Downslope downslope,
                                         int sine_samples_per_period) {
  const double sign = downslope == Downslope::toward_negative_x ? 1.0 : -1.0;
  AccelerationHistory history;
  history.time_s = sample_times(motion, sine_samples_per_period);
  history.acceleration_m_s2.reserve(history.time_s.size());
  for (const double t : history.time_s) {
    history.acceleration_m_s2.push_back(sign * base_acceleration(motion, t));
  }
  return history;
}

NewmarkResult scenario_sliding_block(const Scenario& scenario, double yield_coefficient,
                                     Downslope downslope) {
  const SlidingBlock block{yield_coefficient, scenario.gravity_loading.gravity};
  return integrate_sliding_block(driving_acceleration(scenario.ground_motion, downslope), block);
}

}  // namespace slopesph::newmark
