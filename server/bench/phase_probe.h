// The solver's pair phases called one by one on the state a step left, for the phase split and
// for validation. The phases are pure functions of the particle state, so calling them again
// changes nothing in the simulation.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "solver/simulation_impl.h"

namespace slopesph::bench {

struct PhaseTimes {  // CPU ms (all threads) per call, median over the repetitions
  double neighbour_rebuild = 0.0;
  double pair_kernel = 0.0;
  double velocity_gradient = 0.0;
  double momentum = 0.0;
};

PhaseTimes probe_phases(const SimulationImpl& sim, int threads, int repeat);

struct FastForces {
  std::vector<Eigen::Matrix2d> velocity_gradient;
  std::vector<Vec2> internal, viscous, total;  // total = internal + viscous
};

// The fast pair loops' L and accelerations for the current state.
FastForces fast_forces(const SimulationImpl& sim, int threads);

}  // namespace slopesph::bench
