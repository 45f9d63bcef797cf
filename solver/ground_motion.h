// Horizontal base acceleration a_g(t) during shaking: a ramped sine (seed Figure 5) or a recorded
// series (e.g. JMA Kobe 1995, seed Figure 1c). t is measured from the start of shaking.
#pragma once

#include "solver/scenario.h"

namespace slopesph {

double shaking_duration(const GroundMotion& motion);                // s
double base_acceleration(const GroundMotion& motion, double time);  // m/s^2

// Gravity during loading, seed eq. 18 read as a quarter-sine ramp (validation.md section 8):
// g sin(pi t / 2T) for t < T, g afterwards. t is measured from the start of loading.
double ramped_gravity(const GravityLoading& loading, double time);  // m/s^2

}  // namespace slopesph
