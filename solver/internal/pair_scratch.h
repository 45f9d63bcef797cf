// The working memory of the two pair loops (forces.h, csph.h): refilled by every call and kept
// between calls only so that its allocations are reused. Internal to the library: it holds GCC
// vector-extension lanes (half_pairs.h), whose layout follows the solver's -march.
#pragma once

#include <vector>

#include "solver/internal/half_pairs.h"
#include "solver/load_balance.h"

namespace slopesph {

// What the CSPH loop reads of a particle, packed into one cache line: a pair then loads one line
// of its partner instead of one from each of three arrays (~10 % of that loop,
// docs/performance.md). Lanes: x, y (m), vx, vy (m/s), volume V = m / rho (m^2), then three
// zeros.
struct GradientState {
  Lanes lanes;
};
constexpr int kVolumeLane = 4;

struct PairScratch {
  std::vector<GradientState> gradient_state;      // CSPH loop, all particles
  HalfPairSums sums;                              // both loops, one after the other
  LoadBalance gradient_balance, momentum_balance;  // each loop's split between threads
};

}  // namespace slopesph
