// The running integrals of the energy budget (energy-and-boundaries.md section 2; observer.h
// Energies). Leapfrog (seed eqs. 15-16) kicks v from t - dt/2 to t + dt/2 with the accelerations
// of time t, so the work of each force over that kick is exactly m a_c . (v_old + v_new) / 2 dt:
// the kinetic energy at the half steps then telescopes to the sum of the works, to round-off,
// and only the stress side (strain energy against stress power) carries a discretisation error.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include <Eigen/Core>

namespace slopesph {

// What one kick adds, J/m: the work of each part of the acceleration (negative for dissipation).
enum WorkTerm : std::size_t {
  kStressWork,      // the stresses (seed eq. 7), minus the stress power
  kArtificialWork,  // the artificial stress (Gray et al. 2001)
  kViscousWork,     // the artificial viscosity (seed eqs. 12-14)
  kDampingWork,     // gravity-loading damping (seed eq. 19) or Rayleigh damping (seed eqs. 8-11)
  kGravityWork,     // gravity, the body force (0, -g)
  kBaseWork,        // the base motion's inertial force (-a_g, 0) in the base frame
  kSideDashpotWork,  // the free-field sides' dashpots (free_field.h)
  kSideStressWork,   // the free-field ghosts' stress and motion (kick and strain-power parts)
  kWorkTerms
};
using Works = std::array<double, kWorkTerms>;

// Sums per-particle works in fixed chunks of the particle order and the chunks in order, so the
// totals do not depend on the thread count (results must not, bitwise).
constexpr std::size_t kWorkChunk = 1024;

inline Works sum_chunks(const std::vector<Works>& chunks) {
  Works total{};
  for (const Works& c : chunks)
    for (std::size_t k = 0; k < kWorkTerms; ++k) total[k] += c[k];
  return total;
}

}  // namespace slopesph
