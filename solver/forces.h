// The two pair loops of a step, over a precomputed neighbour list:
//  1. velocity gradient with the CSPH correction (Chen et al. 1999; seed eq. 5):
//       L_i = sum_j V_j (v_j - v_i) (x) C_i g_ij,   g_ij = grad_i W(x_i - x_j),   V = m / rho,
//     C_i the particle's GradientCorrection (particles.h);
//  2. momentum, seed eq. 7 in its energy-conjugate corrected form (Bonet & Lok 1999, CMAME 180):
//       a_i = (1 / rho_i) sum_j V_j (T_i + T_j) g_ij + (viscosity, artificial stress),
//     T = sigma C, which is seed eq. 7's m_j (sigma_i / rho_i^2 + sigma_j / rho_j^2) where C = I
//     and the density is uniform; with volumes it stays the divergence of sigma where the density
//     jumps (a layer or a water table), where the mass form gives a spurious interface force. It
//     is -dP/dv of the stress power P = sum_i V_i sigma_i : L_i, so for any state
//     sum_i m_i v_i . a_i = -P to round-off, the pair forces cancel (linear momentum) and, where
//     every L_i is exact for linear fields, so do their moments (angular momentum). Sign
//     convention: tension positive, g_ij points from i toward j (dW/dr < 0), so a compressed
//     pair pushes apart. The base enters as partners with T = sigma (C = I; its stress
//     extrapolated in gravity loading, following Hooke in shaking, boundaries.h) and the wall
//     ghosts with their source's T mirrored: the identity then includes the base's own term
//     V_b sigma_b : L_b (v_b = 0; a moving compliant base and free-field ghosts, which move with
//     their own velocities and stresses, add terms of their own, booked as boundary work).
//     While shaking with stiffness-proportional Rayleigh damping the columns carry the damping
//     stress too, T = (sigma + sigma_d) C (stress_update.h: DampingStress).
//     Monaghan (1989) artificial viscosity (seed eqs. 12-14) and the artificial stress of Gray,
//     Monaghan & Swift (2001) against tensile instability are pair terms on plain g_ij, in their
//     mass form m_j Pi_ij = V_j rho_i rho_j Pi_ij / rho_i (so symmetric in the pair).
// Pair terms know nothing about how the neighbours were found. Every loop gives each thread a
// fixed range of particles and sums each particle's terms in list order: results do not depend
// on the thread count, bitwise.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "solver/kernel.h"
#include "solver/load_balance.h"
#include "solver/neighbour_search.h"
#include "solver/particles.h"

namespace slopesph {

// The working memory of the pair loops (solver/internal/pair_scratch.h): what a loop refills on
// every call, kept by the caller only so that its allocations are reused. Opaque here: it holds
// the loops' vector lanes.
struct PairScratch;
struct PairScratchDeleter {
  void operator()(PairScratch* scratch) const;
};
using PairScratchPtr = std::unique_ptr<PairScratch, PairScratchDeleter>;
PairScratchPtr make_pair_scratch();

// What the momentum loop reads of a particle besides its mass, position and velocity, one array
// per quantity: a run of consecutive particles is then one vector load (momentum_pairs.cc).
struct MomentumColumns {
  std::vector<double> density;             // kg/m^3
  std::vector<double> volume;              // V = m / rho, m^2 (per m of thickness)
  std::vector<double> sxx, sxy, syx, syy;  // T = sigma C (+ sigma_d C), Pa (sigma at C = I)
  std::vector<std::uint8_t> tensile;       // R_j != 0
};

// Per listed entry k = (i, j) of a receiver i (soil particle; the pair loops read the entries
// k >= upper[i], each pair once from its lower index): the gradient factor F_ij,
// grad_i W(x_i - x_j) = F_ij (x_i - x_j), for the CSPH loop (the momentum loop evaluates the
// kernel where it needs it). Entries of other queries are not filled.
struct PairCache {
  std::vector<double> gradient_factor;  // dW/dr / r, 1/m^4
  std::size_t block = 1;  // receivers per block of the half-pair loops (pair_index_span)
  LoadBalance kernel_balance;  // the split of compute_pair_cache's flat loop
};

// Fills the cache for the current positions (and `block` for the list).
void compute_pair_cache(const Particles& p, const NeighbourList& list,
                        const CubicSplineKernel& kernel, PairCache& cache, int threads);
// The same in parts, for a caller that fuses it into a parallel region of its own:
// prepare_pair_cache outside the region, then fill_pair_cache by every thread of it (no barrier:
// the caller's next barrier completes the cache).
void prepare_pair_cache(const Particles& p, const NeighbourList& list, PairCache& cache,
                        int threads);
void fill_pair_cache(const Particles& p, const NeighbourList& list,
                     const CubicSplineKernel& kernel, PairCache& cache);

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

// The momentum loop in parts, for a caller that fuses the per-particle work after it into the
// same parallel region (see csph.h). The columns are a stage's product, passed on explicitly: the
// stress update writes the soil's (update_stresses, from values still in registers) and the
// boundary stage the rest, after the base stress and the ghosts (pack_momentum_columns with
// `from` = p.soil); a caller without a stress update packs them all (`from` = 0).
// Outside the region: size_momentum_columns and prepare_momentum_sums. Inside it:
// pack_momentum_columns (an orphaned loop over [from, real) and the ghosts, each ghost from its
// source's columns), then accumulate_momentum_sums; then momentum_accelerations(scratch, i, ...)
// gives particle i's parts.
void size_momentum_columns(const Particles& p, MomentumColumns& columns);
// With `base_damping`, the stiffness-proportional damping stress of the base (stress_update.h
// DampingStress): base particle b carries (*base_damping)[b - p.soil] (beta times its
// constitutive rate) in its columns with its stress, T = (sigma + sigma_d) C, as the soil does; a
// mirror ghost takes its source's columns, damping stress included; a free-field ghost has none.
void pack_momentum_columns(const Particles& p, MomentumColumns& columns, std::size_t from,
                           const std::vector<Stress>* base_damping = nullptr);
void prepare_momentum_sums(const Particles& p, PairScratch& scratch, int threads);
void accumulate_momentum_sums(const Particles& p, const NeighbourList& list, const PairCache& cache,
                              const MomentumColumns& columns, const MomentumParameters& parameters,
                              PairScratch& scratch);

// Soil particle i's accelerations after accumulate_momentum_sums, m/s^2: from the stresses (seed
// eq. 7; with the damping stress where the columns carry it), the artificial viscosity and the
// artificial stress (zero when it is off).
struct MomentumAccelerations {
  Vec2 stress, viscous, artificial;
  Vec2 internal() const { return stress + artificial; }  // what the stresses and R exert
};
MomentumAccelerations momentum_accelerations(const PairScratch& scratch, std::size_t i,
                                             double density, bool artificial_stress);

// The model's pair forces on each base particle b (N/m, index b - p.soil), from b's full
// neighbour list with the momentum loop's pair terms: F_b = m_b sum_j m_j (P g - Pi g + R term),
// the stress part, the artificial viscosity's and the artificial stress's apart. A compliant base
// balances them with its dashpots (compliant_base.h). Reads the packed columns of every particle.
struct BaseForces {
  std::vector<Vec2> stress, viscous, artificial;
};
void base_pair_forces(const Particles& p, const NeighbourList& list, const MomentumColumns& columns,
                      const MomentumParameters& parameters, BaseForces& forces, int threads);

// Fills, for soil particles, internal (stress + artificial stress) and viscous accelerations,
// packing every column from the particles' current state.
void compute_stress_accelerations(const Particles& p, const NeighbourList& list,
                                  const PairCache& cache, const MomentumParameters& parameters,
                                  PairScratch& scratch, MomentumColumns& columns,
                                  std::vector<Vec2>& internal, std::vector<Vec2>& viscous,
                                  int threads);
// The same with working memory of its own (tests, one-off callers).
void compute_stress_accelerations(const Particles& p, const NeighbourList& list,
                                  const PairCache& cache, const MomentumParameters& parameters,
                                  std::vector<Vec2>& internal, std::vector<Vec2>& viscous,
                                  int threads);

}  // namespace slopesph
