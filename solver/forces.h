// The two pair loops of a step, over a precomputed neighbour list:
//  1. velocity gradient with the CSPH correction (Chen et al. 1999; seed eq. 5);
//  2. momentum (seed eq. 7) with Monaghan (1989) artificial viscosity (seed eqs. 12-14) and the
//     artificial stress of Gray, Monaghan & Swift (2001) against tensile instability.
// Pair terms know nothing about how the neighbours were found. Every loop gives each thread a
// fixed range of particles and sums each particle's terms in list order: results do not depend
// on the thread count, bitwise.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "solver/kernel.h"
#include "solver/neighbour_search.h"
#include "solver/particles.h"

namespace slopesph {

// A symmetric in-plane tensor, for the per-particle factors of the momentum loop.
struct Symmetric2 {
  double xx = 0.0, xy = 0.0, yy = 0.0;
};

// Accumulators of the half-pair momentum loop. Soil particles are cut into blocks of at least
// the largest index distance of a soil pair, so that a pair (i, j), i < j, reaches at most the
// next block. What i adds to j goes to `same_*` when j is in i's block and to `next_*` otherwise;
// each has one writer (the thread of that block) adding in ascending i, and the total
// (own + same) + next is formed in that fixed order. Threads take whole blocks, so the result is
// the same, bitwise, for any thread count, without atomics.
struct HalfPairSums {
  std::vector<Vec2> same_internal, same_viscous, next_internal, next_viscous;  // m/s^2
};

// Kernel value and gradient grad_i W(x_i - x_j) per listed pair, in list order (both orders of a
// pair, evaluated once). The mutable members are scratch
// the pair loops refill on every call and keep only to reuse their memory: per-particle factors
// (all particles, ghosts included) so that no loop divides per pair, and the block sums.
struct PairCache {
  std::vector<double> kernel;                         // 1/m^2
  std::vector<Vec2> gradient;                         // 1/m^3
  mutable std::vector<double> volume;                 // m_j / rho_j, m^2 per m
  mutable std::vector<Symmetric2> scaled_stress;      // sigma_j / rho_j^2, Pa m^6/kg^2
  mutable std::vector<Symmetric2> scaled_artificial;  // R_j (already / rho_j^2)
  std::size_t block = 1;  // soil particles per block of the half-pair loops (pair_index_span)
  mutable HalfPairSums half_pair_sums;
  mutable std::vector<Eigen::Matrix2d> same_moment, same_raw, next_moment, next_raw;  // csph.h
};

void compute_pair_cache(const Particles& p, const NeighbourList& list,
                        const CubicSplineKernel& kernel, PairCache& cache, int threads);

struct MomentumParameters {
  double smoothing_length;     // h, m
  double sound_speed;          // c in eq. 12, m/s (the P-wave speed)
  double viscosity_alpha;      // linear term
  double viscosity_beta;       // quadratic term
  double viscosity_eta;        // phi = eta h in eq. 13
  bool artificial_stress;      // Gray et al. (2001)
  double artificial_exponent;  // n
  double kernel_at_spacing;    // W(dp), 1/m^2
};

// The momentum parameters of a scenario: h, c = Vp, the viscosity and artificial-stress settings.
MomentumParameters momentum_parameters(const Scenario& scenario);

// R_i of Gray et al. (2001): -epsilon sigma_a / rho^2 for each tensile principal stress.
Stress artificial_stress(const Stress& stress, double density, double coefficient);

// Fills, for soil particles, internal (stress + artificial stress) and viscous accelerations.
void compute_stress_accelerations(const Particles& p, const NeighbourList& list,
                                  const PairCache& cache, const MomentumParameters& parameters,
                                  std::vector<Vec2>& internal, std::vector<Vec2>& viscous,
                                  int threads);

}  // namespace slopesph
