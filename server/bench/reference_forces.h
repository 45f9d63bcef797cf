// The plain reference loops the benchmark validates the fast pair loops against: every pair
// visited from both sides, the kernel evaluated where it is used, divisions where the textbook
// writes them (seed eqs. 5, 7, 12-14; Gray, Monaghan & Swift 2001). Kept simple on purpose:
// this is the definition of what the fast code must compute, not a second fast path.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "solver/forces.h"
#include "solver/particles.h"

namespace slopesph::bench {

struct ReferenceForces {
  std::vector<Eigen::Matrix2d> velocity_gradient;  // L_i, 1/s (soil)
  std::vector<Vec2> internal;                      // stress + artificial stress, m/s^2 (soil)
  std::vector<Vec2> viscous;                       // artificial viscosity, m/s^2 (soil)
};

// Reference L, internal and viscous accelerations of every soil particle for the current state
// (positions, velocities, densities, stresses and ghosts as the step left them).
ReferenceForces reference_forces(const Particles& p, const CubicSplineKernel& kernel,
                                 const MomentumParameters& m);

// Largest |a_i - b_i| over soil particles divided by the largest |b_i|.
double max_relative_difference(const std::vector<Vec2>& a, const std::vector<Vec2>& b);
double max_relative_difference(const std::vector<Eigen::Matrix2d>& a,
                               const std::vector<Eigen::Matrix2d>& b);

}  // namespace slopesph::bench
