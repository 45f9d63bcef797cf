// The scenario's ground motion as the Newmark block's input, and the block's result for a scenario:
// the function the summary calls with the limit-equilibrium k_y.
//
// Sign convention. The solver shakes the base with a_g(t) along +x (solver/ground_motion.h); in
// the base's frame the soil feels the inertial body force -a_g per unit mass (solver/
// simulation_run.cc, Forcing). The parametric slope's face looks toward -x (solver/geometry.h:
// crest on the right, toe on the left), so downslope is -x and the downslope-driving acceleration
// is +a_g(t): the block slides while the base accelerates toward +x, into the slope, faster than
// k_y g. A face looking toward +x is driven by -a_g(t). Only that sign enters (one-directional:
// the block never slides upslope).
#pragma once

#include "newmark/sliding_block.h"
#include "solver/scenario.h"

namespace slopesph::newmark {

enum class Downslope { toward_negative_x, toward_positive_x };

// Samples per period of a sine: piecewise-linear interpolation of A sin(omega t) errs by at most
// (omega dt)^2 / 8 of A, 4.9e-6 at 1000 samples, and the displacement converges as dt^2 (the
// integral of a second-order interpolation error; the start and stop times move by O(dt^2) where
// v is 0 or its slope a - a_y is small, so they add no lower order). Relative to u the error is
// about that bound times A / (A - k_y g): 1.1e-5 for the seed's 600 gal and k_y = 0.33
// (tests/verification/newmark_properties_test.cc measures it against 4000 samples).
constexpr int kSineSamplesPerPeriod = 1000;

// The downslope-driving acceleration of the motion, m/s^2, piecewise linear: a record at its own
// step (the solver interpolates a record linearly between samples, so the block sees exactly the
// solver's motion), a sine at kSineSamplesPerPeriod per period with the ramp's corners added as
// breakpoints (the envelope is only piecewise smooth), no motion as an empty history.
AccelerationHistory driving_acceleration(const GroundMotion& motion, Downslope downslope,
                                         int sine_samples_per_period = kSineSamplesPerPeriod);

// The Newmark block of yield coefficient k_y under the scenario's motion, with its gravity
// (gravity_loading.gravity).
NewmarkResult scenario_sliding_block(const Scenario& scenario, double yield_coefficient,
                                     Downslope downslope = Downslope::toward_negative_x);

}  // namespace slopesph::newmark
