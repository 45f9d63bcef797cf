// The smallest slope that exercises a whole run: 10 m high at 2 m spacing, 0.5 s of gravity
// loading, 0.5 s of sine shaking. A few hundred particles, a few thousand steps: seconds.
#pragma once

#include "solver/scenario.h"

namespace slopesph::testing {

inline Scenario tiny_slope_scenario() {
  Scenario s;
  s.name = "tiny-slope";
  s.geometry.slope.height = 10.0;
  s.geometry.slope.crest_width = 10.0;
  s.geometry.slope.toe_width = 10.0;
  s.geometry.slope.foundation_depth = 4.0;
  s.discretization.particle_spacing = 2.0;
  s.gravity_loading.duration = 0.5;
  s.ground_motion.type = GroundMotion::Type::sine;
  s.ground_motion.frequency = 2.0;
  s.ground_motion.amplitude = 4.0;  // m/s^2 (400 gal)
  s.ground_motion.duration = 0.5;
  s.ground_motion.ramp = 0.1;
  s.output.frame_interval = 0.125;
  s.output.sample_interval = 0.01;
  s.output.monitors = {{"crest", Vec2(25.0, 14.0)}, {"toe", Vec2(5.0, 4.0)}};
  return s;
}

}  // namespace slopesph::testing
