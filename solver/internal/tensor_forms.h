// The 2x2 forms of the particles' tensors and their mirror images across a vertical wall, shared
// by the side boundaries (boundaries.cc) and the free-field sides (free_field.cc). Solver sources
// only. (reference_forces.cc keeps its own on purpose: it is the independent brute-force check.)
#pragma once

#include <Eigen/Core>

#include "solver/particles.h"
#include "solver/stress.h"

namespace slopesph {

// Reflection x -> -x: sigma_xy and C_xy change sign, the diagonal stays.
inline Stress mirrored(const Stress& s) { return {s.xx, s.yy, s.zz, -s.xy}; }
inline GradientCorrection mirrored(const GradientCorrection& c) { return {c.xx, -c.xy, c.yy}; }

// The symmetric correction matrix C (csph.h) as a matrix.
inline Eigen::Matrix2d matrix(const GradientCorrection& c) {
  Eigen::Matrix2d m;
  m << c.xx, c.xy, c.xy, c.yy;
  return m;
}

}  // namespace slopesph
