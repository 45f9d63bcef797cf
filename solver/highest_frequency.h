// The highest circular frequency of the solver's own linear elastic operator on the current
// particles, for the damped time-step limit (sph-solids.md: stiffness-proportional damping limits
// the explicit step; the limit itself is in damping.h). Global estimate by power iteration, as
// explicit finite-element codes estimate their stable increment: the operator K maps a
// displacement field u to the acceleration of the linear elastic step, the CSPH gradient of u
// (seed eq. 5), Hooke's stress of its symmetric part, and the SPH divergence of that stress
// (seed eq. 7), with the base held, the side columns on rollers and the ghosts mirrored. Its
// modes satisfy K u = -w^2 u; the iteration converges to the largest |w^2|, which on the seed
// slope is a mode at the crest corner with w ~ 0.56 (2 Vp / dp) (docs/performance.md).
// The damping operator K_d is the same with each particle's stress weighted by beta_i / beta
// (damping.h, the stiffness-proportional damping stress) and no base stress (the damping stress
// has none); beta K_d's highest eigenvalue beta w_d^2 sets the damped step limit.
#pragma once

#include <vector>

#include "solver/forces.h"
#include "solver/kernel.h"
#include "solver/neighbour_search.h"
#include "solver/particles.h"
#include "solver/scenario.h"

namespace slopesph {

// |K u / |K u| + u / |u|| below which u is an eigenvector and w exact to round-off.
constexpr double kFrequencyConverged = 1e-6;

enum class FrequencyOperator { elastic, damping };

struct FrequencyEstimate {
  double omega = 0.0;      // rad/s, sqrt(|K u| / |u|) at the last iteration
  double residual = 0.0;   // |K u / |K u| + u / |u||: how far u is from an eigenvector
  int iterations = 0;      // done (fewer than asked once converged)
  std::vector<Vec2> mode;  // the soil displacement field of the last iteration (unit norm)
};

// At most `iterations`, fewer once the mode has converged (kFrequencyConverged). `start`: the
// previous estimate's mode (warm start) or empty. Deterministic pseudo-random noise (10 % of an
// entry) is added to it, so that a mode that has grown elsewhere since is found too when it is
// clearly higher: its share grows by (w_new / w_old)^2 per iteration, x2000 in 40 iterations
// for 10 % higher. Power iteration approaches w from below. The result does not depend on the
// thread count. Works in place: the particles' velocities and stresses are used as scratch and
// put back bitwise (whole arrays, ghosts included, so the ghosts need no update) before it
// returns; `cache` is refilled for the current positions and its scratch overwritten, as every
// step does before it reads the cache.
FrequencyEstimate highest_elastic_frequency(const Scenario& scenario, Particles& particles,
                                            const NeighbourList& list, PairCache& cache,
                                            const std::vector<Vec2>& start, int iterations,
                                            int threads,
                                            FrequencyOperator kind = FrequencyOperator::elastic);

}  // namespace slopesph
