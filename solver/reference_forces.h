// The plain reference loops that the fast pair loops are checked against (tests/unit and
// `slopesph bench`): every pair visited from both sides by a brute-force cell search, the kernel
// from CubicSplineKernel where it is used, Eigen matrices, divisions where the textbook writes
// them. Written from the formulas alone, without the fast loops' shared templates:
//   C_i = (sum_j V_j (x_j - x_i) (x) g_ij)^-1, V_j = m_j / rho_j, I where that matrix is
//         near-singular (seed eq. 5, csph.h); base particles I; ghosts their source's,
//         mirrored across the wall
//   L_i = sum_j V_j (v_j - v_i) (x) C_i g_ij
//   a_i = sum_j (V_j / rho_i) (sigma_i C_i + sigma_j C_j) g_ij + sum_j m_j f_ij^n (R_i + R_j) g_ij
//         - sum_j m_j Pi_ij g_ij
// with g_ij = grad_i W(x_i - x_j) (seed eqs. 5, 7, 12-14 in the energy-conjugate form of forces.h;
// Gray, Monaghan & Swift 2001). Slow on purpose: the definition of what the fast code computes.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "solver/forces.h"
#include "solver/particles.h"

namespace slopesph {

struct ReferenceForces {
  std::vector<Eigen::Matrix2d> velocity_gradient;  // L_i, 1/s (soil)
  std::vector<GradientCorrection> correction;      // C_i (every particle, ghosts included)
  std::vector<Vec2> internal;                      // stress + artificial stress, m/s^2 (soil)
  std::vector<Vec2> viscous;                       // artificial viscosity, m/s^2 (soil)
};

// Which corrections the momentum loop takes: computed here from the current state, or those the
// particles carry (p.correction). A step computes C in its stress update from the volumes before
// the update's density change and the momentum loop then uses it, so a stepped state is checked
// with its own C (it differs from a fresh one by the density change of one step).
enum class ReferenceCorrections { computed, carried };

// Reference C, L, internal and viscous accelerations of every soil particle for the current
// state (positions, velocities, densities, stresses and ghosts as the step left them).
ReferenceForces reference_forces(const Particles& p, const CubicSplineKernel& kernel,
                                 const MomentumParameters& m,
                                 ReferenceCorrections corrections = ReferenceCorrections::computed);

// Largest |a_i - b_i| over soil particles divided by the largest |b_i|.
double max_relative_difference(const std::vector<Vec2>& a, const std::vector<Vec2>& b);
double max_relative_difference(const std::vector<Eigen::Matrix2d>& a,
                               const std::vector<Eigen::Matrix2d>& b);

}  // namespace slopesph
