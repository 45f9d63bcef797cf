// Corrective SPH (Chen, Beraun & Carney 1999; seed eqs. 4-5).
// With the pair gradient g_ij = grad_i W(x_i - x_j) and the volume weights V_j = m_j / rho_j of
// seed eq. 5 (any common weight gives a gradient exact for linear fields; volumes, unlike masses,
// stay right where the density jumps, at a soil interface or a water table):
//   M_i = sum_j V_j (x_j - x_i) (x) g_ij     (~ identity with full support, symmetric)
//   grad f_i = M_i^-1 sum_j V_j (f_j - f_i) g_ij    (exact for linear f)
// For a vector field v: L_i = [sum_j V_j (v_j - v_i) (x) g_ij] M_i^-1, L_ab = dv_a / dx_b,
// and the particle's GradientCorrection is C_i = M_i^-1 (I on fallback).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "solver/forces.h"

namespace slopesph {

// Below this |det M| (1 with full support, ~0.5 on a flat free surface, ~0.25 at a corner)
// the particle's neighbourhood is too one-sided to invert M reliably.
constexpr double kCsphMinDeterminant = 0.05;

struct CsphCorrection {
  Eigen::Matrix2d inverse;  // M^-1 (normalised by rho_i, dimensionless), or the identity on fallback
  bool fallback;            // true when M was near-singular and the uncorrected gradient is used
};

// M is symmetric (its lower triangle is not read).
CsphCorrection csph_correction(const Eigen::Matrix2d& moment);

// L_i = dv/dx at every soil particle, and its GradientCorrection in p.correction; returns the
// number of CSPH fallbacks. One loop over pairs accumulates M and the raw gradient of both ends
// (the pair factor (x_j - x_i) (x) g_ij is the same for i and j, weighted by V_j and V_i), with
// the blocks of half_pairs.h, so the result does not depend on the thread count.
long compute_velocity_gradients(Particles& p, const NeighbourList& list, const PairCache& cache,
                                PairScratch& scratch, std::vector<Eigen::Matrix2d>& gradients,
                                int threads);
// The same with working memory of its own (tests, one-off callers).
long compute_velocity_gradients(Particles& p, const NeighbourList& list, const PairCache& cache,
                                std::vector<Eigen::Matrix2d>& gradients, int threads);

// The two halves of compute_velocity_gradients, for a caller that fuses the per-particle work
// after it into the same parallel region. Call prepare_gradient_sums outside the region and
// accumulate_gradient_sums inside; corrected_gradient(i) is valid after accumulate_gradient_sums
// returned on every thread (its orphaned loop ends with a barrier). It packs the particles'
// states first, in an orphaned loop that ends with a barrier, and only then reads the pair cache:
// a cache filled earlier in the same region (fill_pair_cache, forces.h) is complete by then.
void prepare_gradient_sums(const Particles& p, PairScratch& scratch, int threads);
void accumulate_gradient_sums(const Particles& p, const NeighbourList& list,
                              const PairCache& cache, PairScratch& scratch);
CsphCorrection corrected_gradient(const PairScratch& scratch, std::size_t i,
                                  Eigen::Matrix2d& gradient);
// C_i = M_i^-1 of a correction (particles.h).
GradientCorrection gradient_correction(const CsphCorrection& correction);

// Shepard-normalised interpolation (seed eq. 4): sum V_j f_j W_ij / sum V_j W_ij.
template <typename Value>
Value shepard_average(const Value& weighted_sum, double weight_sum, const Value& fallback) {
  return weight_sum > 0.0 ? Value((1.0 / weight_sum) * weighted_sum) : fallback;
}

}  // namespace slopesph
