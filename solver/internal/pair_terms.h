// Per-pair formulas shared by the pair-kernel pass (forces.cc) and the momentum loop
// (momentum_pairs.cc); solver sources only (lanes.h): the cubic spline and its gradient factor,
// Monaghan's viscosity (seed eqs. 12-13) and the artificial-stress factor of Gray, Monaghan & Swift
// (2001). Inline and branch-free, so that loops over pairs vectorise with them.
#pragma once

#include <cmath>
#include <type_traits>

#include "solver/forces.h"
#include "solver/kernel.h"
#include "solver/internal/lanes.h"

namespace slopesph {

// W(r) and the gradient factor dW/dr / r of kernel.h's cubic spline, branch-free, for one
// distance (double) or eight (Lanes) with the same operations (Liu & Liu 2003, eq. 3.6;
// alpha_d = W(0) = 10 / (7 pi h^2)). The bench's reference loop checks these against
// CubicSplineKernel::value and ::derivative.
struct SplinePair {
  double norm, inv_h, inv_h2;  // 1/m^2, 1/m, 1/m^2

  explicit SplinePair(const CubicSplineKernel& kernel)
      : norm(kernel.value(0.0)), inv_h(1.0 / kernel.h()), inv_h2(inv_h * inv_h) {}

  // Inner branch (q < 1): dW/dr / r = a / h^2 (-3 + 2.25 q); outer (1 <= q < 2):
  // -0.75 a / h^2 (2 - q)^2 / q, written as -0.75 a / h (2 - q)^2 / r.
  template <typename T>
  T gradient_factor(T r) const {
    const T q = r * inv_h;
    const T t = larger(2.0 - q, splat<T>(0.0));
    const T inner = norm * inv_h2 * (-3.0 + 2.25 * q);
    const T outer = -0.75 * norm * inv_h * t * t / larger(r, splat<T>(1e-300));
    return q < 1.0 ? inner : outer;
  }

  // Inner branch: W = a (1 - 1.5 q^2 + 0.75 q^3); outer: W = a/4 (2 - q)^3.
  template <typename T>
  T value(T r) const {
    const T q = r * inv_h;
    const T t = larger(2.0 - q, splat<T>(0.0));
    const T inner = norm * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
    const T outer = 0.25 * norm * t * t * t;
    return q < 1.0 ? inner : outer;
  }
};

// f^n of Gray et al. (2001), f = W_ij / W(dp); n = 4 (the default) without pow.
template <bool kFourth, typename T>
T artificial_stress_factor(T f, const MomentumParameters& m) {
  if constexpr (kFourth) {
    const T f2 = f * f;
    return f2 * f2;
  } else if constexpr (std::is_same_v<T, double>) {
    return std::pow(f, m.artificial_exponent);
  } else {
    for (int l = 0; l < static_cast<int>(kGroup); ++l) f[l] = std::pow(f[l], m.artificial_exponent);
    return f;
  }
}

// The viscosity constants of Monaghan's Pi_ij (seed eqs. 12-13).
struct Viscosity {
  double h, alpha_c, beta, phi2;  // m, m/s, -, m^2

  explicit Viscosity(const MomentumParameters& m)
      : h(m.smoothing_length),
        alpha_c(m.viscosity_alpha * m.sound_speed),
        beta(m.viscosity_beta),
        phi2(m.viscosity_eta * m.viscosity_eta * m.smoothing_length * m.smoothing_length) {}
};

// Seed eq. 13, phi_ij = h (v_j - v_i) . (x_j - x_i) / (|x_j - x_i|^2 + phi^2) (written here with
// v_ij . x_ij, the same product), and seed eq. 12, Pi_ij = (-alpha c phi_ij + beta phi_ij^2) /
// rho_mean, acting on approaching pairs only (phi_ij < 0), as in Monaghan (1989); seed eq. 14 adds
// Pi_ij to the pair's stress term, so the viscous acceleration is -sum_j m_j Pi_ij grad_i W_ij.
// Pi_ij without a branch and with one division: mu = h min(v_ij . x_ij, 0) / (r^2 + phi^2) is zero
// for separating pairs; Pi = (-alpha c mu + beta mu^2) / rho_mean, rho_mean = (rho_i + rho_j) / 2,
// written over the common denominator (r^2 + phi^2)^2 (rho_i + rho_j).
template <typename T>
T viscosity_term(T approach, T r2, T density_sum, const Viscosity& v) {
  const T h_approach = v.h * smaller(approach, splat<T>(0.0));
  const T d = r2 + v.phi2;
  return 2.0 * h_approach * (v.beta * h_approach - v.alpha_c * d) / (d * d * density_sum);
}

}  // namespace slopesph
