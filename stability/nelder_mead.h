// Nelder & Mead (1965) downhill simplex, in the standard coefficients (reflection 1, expansion 2,
// contraction 1/2, shrink 1/2; Lagarias et al. 1998). Handles an objective that is infinity off
// its domain: such points are never accepted.
#pragma once

#include <array>
#include <functional>

namespace slopesph::stability {

using Point3 = std::array<double, 3>;

struct SimplexMinimum {
  Point3 point;
  double value;
  long evaluations;
};

// From `start` with initial steps `step` along each axis; stops when every vertex lies within
// `tolerance` (each coordinate) of the best one, or after `max_evaluations`.
SimplexMinimum nelder_mead(const std::function<double(const Point3&)>& f, const Point3& start,
                           const Point3& step, double tolerance, long max_evaluations);

}  // namespace slopesph::stability
