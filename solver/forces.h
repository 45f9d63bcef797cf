// The two pair loops of a step, over a precomputed neighbour list:
//  1. velocity gradient with the CSPH correction (Chen et al. 1999; seed eq. 5);
//  2. momentum (seed eq. 7) with Monaghan (1989) artificial viscosity (seed eqs. 12-14) and the
//     artificial stress of Gray, Monaghan & Swift (2001) against tensile instability.
// Pair terms know nothing about how the neighbours were found.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "solver/kernel.h"
#include "solver/neighbour_search.h"
#include "solver/particles.h"

namespace slopesph {

// Kernel value and gradient grad_i W(x_i - x_j) per listed pair, in list order.
struct PairCache {
  std::vector<double> kernel;  // 1/m^2
  std::vector<Vec2> gradient;  // 1/m^3
};

void compute_pair_cache(const Particles& p, const NeighbourList& list,
                        const CubicSplineKernel& kernel, PairCache& cache, int threads);

// L_i = dv/dx at every soil particle; returns the number of CSPH fallbacks.
long compute_velocity_gradients(const Particles& p, const NeighbourList& list,
                                const PairCache& cache, std::vector<Eigen::Matrix2d>& gradients,
                                int threads);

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
