// The per-particle arithmetic of the leapfrog's kick and drift (seed eqs. 15-16) over a run of soil
// particles, with the checks that read the new state (simulation_step.cc: kick_and_drift).
//
// A free function over raw arrays: through the Particles' vectors the compiler kept each running
// sum in memory and reloaded each array's address after every particle (Eigen's vector stores
// may alias anything), which a local loop avoids. Measured on the 30k bench: no change beyond the
// noise (1 thread, CPU time, x1.01): the pass is bound by memory traffic, about 250 bytes per
// particle. The arithmetic and its order are those of the loop it replaced: bitwise the same state.
#pragma once

#include <cstdint>

#include "solver/domain_guard.h"
#include "solver/energy_account.h"

namespace slopesph {

struct KickDriftArrays {
  Vec2 *velocity, *acceleration, *position, *displacement;
  const Vec2 *internal, *artificial, *viscous, *damping;  // the acceleration's parts (m/s^2)
  const Vec2* listed;                                     // positions at the last rebuild, or null
  const double* mass;
  const std::uint8_t* side_fixed;
  // V sigma_d : L of the stiffness damping stress, W/m, or null (AccelerationParts).
  const double* stiffness_power;
};

// What a run of particles found, summed over it in particle order.
struct KickDriftChunk {
  Works works{};          // J/m of each force over the kick (energy_account.h)
  double fastest2 = 0.0;  // m^2/s^2, the largest square speed
  double moved2 = 0.0;    // m^2, the largest square distance from the listed position
  bool nan = false;       // a speed is NaN
  long outside = -1;      // the lowest index outside the domain, -1 when none
};

// Particles [first, end): v += a dt with the side columns held (v_x = a_x = 0), then x += v dt,
// wrapped into the period of a periodic model (domain.h).
// The work of each force over the kick is m (v + a dt / 2) . a_part dt, except the stiffness
// damping's, which rides in the stress part (forces.h): its work is taken from its power at the
// evaluation, -V sigma_d : L dt (the conjugate identity sum m v . a_d = -sum V sigma_d : L, with
// the velocity of the evaluation rather than the kick's mean; docs/validation.md, "Energy
// budget"), and the stress part's work is the rest.
KickDriftChunk kick_and_drift_run(const KickDriftArrays& a, std::size_t first, std::size_t end,
                                  double dt, const Vec2& body, const ModelDomain& domain);

}  // namespace slopesph
