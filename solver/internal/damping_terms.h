// The stiffness-proportional Rayleigh term as a damping stress (damping.h), for one particle
// (double) or eight (Lanes): the weight of a particle's stress rate and the stress itself.
// Solver sources only (lanes.h).
#pragma once

#include "solver/damping.h"
#include "solver/internal/lanes.h"

namespace slopesph {

// beta_i = beta min(1, (kDampingCorrectionBound / c_max)^2), c_max the larger eigenvalue of the
// particle's correction C = M^-1 (symmetric, positive definite; 1 with full support, 2 on a flat
// free surface). The damping operator sum_i V_i beta_i G_i^T D G_i then carries at most
// kDampingCorrectionBound^2 times the stiffness of a full-support neighbourhood per particle,
// however small M's smaller eigenvalue falls (sheared or separating neighbourhoods).
template <typename T>
T damping_weight(double beta, T cxx, T cxy, T cyy) {
  const T half_sum = 0.5 * (cxx + cyy), half_diff = 0.5 * (cxx - cyy);
  const T c_max = half_sum + root(half_diff * half_diff + cxy * cxy);
  const T bound = splat<T>(kDampingCorrectionBound);
  const T ratio = smaller(splat<T>(1.0), bound / c_max);
  return beta * ratio * ratio;
}

}  // namespace slopesph
