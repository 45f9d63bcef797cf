// Newmark (1965) rigid sliding block, one-directional: the permanent displacement of a rigid block
// on a plane under a base acceleration, for a block that slides downslope only.
//
// Newmark, N. M. (1965), "Effects of earthquakes on dams and embankments", Geotechnique 15(2),
// 139-160. With a(t) the base acceleration's downslope-driving part (m/s^2) and a_y = k_y g the
// yield acceleration, the block's velocity relative to the base, v >= 0 (downslope positive), obeys
//   dv/dt = a(t) - a_y   while the block slides (v > 0, or v = 0 and a(t) > a_y),     (N1)
//   v = 0                otherwise (a(t) <= a_y and v = 0: the block sticks),          (N2)
//   du/dt = v            u: the relative (permanent) displacement, m.                  (N3)
// The classical rigid-block form: a_y already holds the slope's geometry and strength (the
// limit-equilibrium k_y), and the block's relative acceleration is not scaled by the plane's
// inclination (as in Jibson 2007 and the closed form of validation.md section 5).
#pragma once

#include <vector>

namespace slopesph::newmark {

// A piecewise-linear acceleration history: straight lines between breakpoints (time_s[i],
// acceleration_m_s2[i]). Times never decrease; two equal times make a jump (a rectangular pulse is
// exact). Before the first breakpoint and after the last the base is at rest (a = 0).
struct AccelerationHistory {
  std::vector<double> time_s;             // s
  std::vector<double> acceleration_m_s2;  // m/s^2, downslope-driving (see scenario_motion.h)
};

// The same history at a fixed step from t = 0: sample i at t = i * time_step_s.
AccelerationHistory uniform_history(double time_step_s, const std::vector<double>& acceleration_m_s2);

struct SlidingBlock {
  double yield_coefficient = 0.0;  // k_y: a_y = k_y g; positive, else a slide would never stop
  double gravity_m_s2 = 9.80665;   // g
};

// One interval of sliding, from the moment a(t) first exceeds a_y to the moment v returns to 0.
struct SlidingEpisode {
  double start_s = 0.0;
  double end_s = 0.0;
  double displacement_m = 0.0;        // slid during this episode
  double peak_velocity_m_s = 0.0;     // the largest v in it (at a(t) = a_y, or at its end points)
};

struct NewmarkResult {
  double permanent_displacement_m = 0.0;  // u at the end: the sum over the episodes
  bool slid = false;
  double sliding_start_s = 0.0;           // the first episode's start; 0 when it never slid
  std::vector<SlidingEpisode> episodes;
  // v and u at every breakpoint of the input, then, when the block still slides after the last
  // one, at the moment it stops on the resting base (a = 0 there: it decelerates at a_y).
  std::vector<double> time_s;
  std::vector<double> relative_velocity_m_s;
  std::vector<double> relative_displacement_m;
};

// Integrates (N1)-(N3) exactly for the piecewise-linear history (to round-off): on each straight
// piece v is a quadratic and u a cubic in time, and the start (a = a_y) and stop (v = 0) times are
// roots of a linear and a quadratic equation. Throws std::invalid_argument for unequal lengths,
// decreasing or non-finite times, non-finite accelerations, k_y <= 0 or g <= 0.
NewmarkResult integrate_sliding_block(const AccelerationHistory& history, const SlidingBlock& block);

}  // namespace slopesph::newmark
