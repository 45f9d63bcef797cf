#include "solver/forces.h"

#include <algorithm>
#include <cmath>

#include "solver/csph.h"
#include "solver/elasticity.h"

namespace slopesph {

namespace {

// W(r) and the gradient factor dW/dr / r of kernel.h's cubic spline in one branch-free pass,
// without a division (Liu & Liu 2003, eq. 3.6; alpha_d = W(0) = 10 / (7 pi h^2)). The bench's
// reference loop checks these against CubicSplineKernel::value and ::derivative.
struct SplinePair {
  double norm, inv_h, inv_h2;  // 1/m^2, 1/m, 1/m^2

  explicit SplinePair(const CubicSplineKernel& kernel)
      : norm(kernel.value(0.0)), inv_h(1.0 / kernel.h()), inv_h2(inv_h * inv_h) {}

  // Inner branch (q < 1): W = a (1 - 1.5 q^2 + 0.75 q^3), dW/dr / r = a / h^2 (-3 + 2.25 q).
  // Outer branch (1 <= q < 2): W = a/4 (2 - q)^3, dW/dr / r = -0.75 a / h^2 (2 - q)^2 / q.
  void evaluate(double r, double& w, double& gradient_factor) const {
    const double q = r * inv_h;
    const double t = std::max(2.0 - q, 0.0);
    const double inner_w = norm * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
    const double inner_g = norm * inv_h2 * (-3.0 + 2.25 * q);
    const double outer_w = 0.25 * norm * t * t * t;
    const double outer_g = -0.75 * norm * inv_h * t * t / std::max(r, 1e-300);
    const bool inner = q < 1.0;
    w = inner ? inner_w : outer_w;
    gradient_factor = inner ? inner_g : outer_g;
  }
};

}  // namespace

// Each pair is evaluated once, from its lower index; its partner entry gets the same kernel value
// and the opposite gradient (grad_j W(x_j - x_i) = -grad_i W(x_i - x_j)), bitwise.
void compute_pair_cache(const Particles& p, const NeighbourList& list,
                        const CubicSplineKernel& kernel, PairCache& cache, int threads) {
  cache.kernel.resize(list.pair_count());
  cache.gradient.resize(list.pair_count());
  cache.block = pair_index_span(list, p.soil);
  const SplinePair spline(kernel);
  const auto queries = static_cast<long>(list.query_count());
#pragma omp parallel for num_threads(threads) schedule(static)
  for (long q = 0; q < queries; ++q) {
    const auto i = static_cast<std::size_t>(q);
    const Vec2 xi = p.position[i];
    for (std::uint32_t k = list.upper[i]; k < list.offsets[i + 1]; ++k) {
      const Vec2 xij = xi - p.position[list.indices[k]];
      double w = 0.0, factor = 0.0;
      spline.evaluate(xij.norm(), w, factor);
      const Vec2 g = factor * xij;
      cache.kernel[k] = w;
      cache.gradient[k] = g;
      const std::uint32_t partner = list.mirror[k];
      if (partner == NeighbourList::kNoMirror) continue;
      cache.kernel[partner] = w;
      cache.gradient[partner] = -g;
    }
  }
}

MomentumParameters momentum_parameters(const Scenario& s) {
  const double dp = s.discretization.particle_spacing;
  const CubicSplineKernel kernel(dp * s.discretization.smoothing_length_ratio);
  const ArtificialViscosity& av = s.artificial_viscosity;
  const ArtificialStress& as = s.artificial_stress;
  return {kernel.h(),  p_wave_speed(s.material), av.alpha, av.beta, av.eta, as.enabled,
          as.exponent, kernel.value(dp)};
}

Stress artificial_stress(const Stress& s, double density, double coefficient) {
  const double centre = 0.5 * (s.xx + s.yy);
  const double half_diff = 0.5 * (s.xx - s.yy);
  const double radius =
      std::sqrt(half_diff * half_diff +
                s.xy * s.xy);  // stresses never overflow a square; hypot is a libm call
  const double major = centre + radius, minor = centre - radius;
  const double scale = -coefficient / (density * density);
  const double r_major = major > 0.0 ? scale * major : 0.0;
  const double r_minor = minor > 0.0 ? scale * minor : 0.0;
  const double cos2 = radius > 0.0 ? half_diff / radius : 1.0;
  const double sin2 = radius > 0.0 ? s.xy / radius : 0.0;
  const double r_centre = 0.5 * (r_major + r_minor), r_radius = 0.5 * (r_major - r_minor);
  return {r_centre + r_radius * cos2, r_centre - r_radius * cos2, 0.0, r_radius * sin2};
}

namespace {

Symmetric2 scaled(const Stress& s, double factor) {
  return {s.xx * factor, s.xy * factor, s.yy * factor};
}

// Called inside a parallel region, after the arrays were sized.
void scale_stresses(const Particles& p, const PairCache& cache) {
  const auto all = static_cast<long>(p.size());
#pragma omp for schedule(static)
  for (long q = 0; q < all; ++q) {
    const auto j = static_cast<std::size_t>(q);
    cache.scaled_stress[j] = scaled(p.stress[j], 1.0 / (p.density[j] * p.density[j]));
    cache.scaled_artificial[j] = scaled(p.artificial_stress[j], 1.0);
  }
}

// f_ij^n of Gray et al. (2001), f = W_ij / W(dp); n = 4 (the default) without pow.
template <bool kFourth>
double artificial_stress_factor(double kernel, const MomentumParameters& m) {
  const double f = kernel / m.kernel_at_spacing;
  if constexpr (kFourth) {
    const double f2 = f * f;
    return f2 * f2;
  }
  return std::pow(f, m.artificial_exponent);
}

// The viscosity constants of Monaghan's Pi_ij (seed eqs. 12-13).
struct Viscosity {
  double h, alpha_c, beta, phi2;  // m, m/s, -, m^2
};

// Pi_ij without a branch: mu = h min(v_ij . x_ij, 0) / (r^2 + phi^2) is zero for separating
// pairs; Pi = (-alpha c mu + beta mu^2) / rho_mean with rho_mean = (rho_i + rho_j) / 2.
double viscosity_term(const Vec2& xij, const Vec2& vij, double density_sum, const Viscosity& v) {
  const double approach = std::min(vij.dot(xij), 0.0);
  const double mu = v.h * approach / (xij.squaredNorm() + v.phi2);
  return 2.0 * mu * (v.beta * mu - v.alpha_c) / density_sum;
}

template <bool kArtificial, bool kFourth>
void momentum_half_pairs(const Particles& p, const NeighbourList& list, const PairCache& cache,
                         const MomentumParameters& m, HalfPairSums& sums, std::size_t block) {
  const Viscosity v{m.smoothing_length, m.viscosity_alpha * m.sound_speed, m.viscosity_beta,
                    m.viscosity_eta * m.viscosity_eta * m.smoothing_length * m.smoothing_length};
  const std::size_t soil = p.soil;
  const auto blocks = static_cast<long>((soil + block - 1) / block);
#pragma omp for schedule(static)
  for (long b = 0; b < blocks; ++b) {
    const std::size_t first = static_cast<std::size_t>(b) * block;
    const std::size_t end = std::min(first + block, soil);
    clear_block(sums.same_internal, sums.next_internal, first, end, block, soil, Vec2::Zero());
    clear_block(sums.same_viscous, sums.next_viscous, first, end, block, soil, Vec2::Zero());
    for (std::size_t i = first; i < end; ++i) {
      const Symmetric2 si = cache.scaled_stress[i], ri = cache.scaled_artificial[i];
      const Vec2 xi = p.position[i], vi = p.velocity[i];
      const double rho_i = p.density[i], mi = p.mass[i];
      Vec2 a_internal = Vec2::Zero(), a_viscous = Vec2::Zero();
      for (std::uint32_t k = list.upper[i]; k < list.offsets[i + 1]; ++k) {
        const std::uint32_t j = list.indices[k];
        const Symmetric2& sj = cache.scaled_stress[j];
        double xx = si.xx + sj.xx, xy = si.xy + sj.xy, yy = si.yy + sj.yy;
        if constexpr (kArtificial) {
          const Symmetric2& rj = cache.scaled_artificial[j];
          const double f = artificial_stress_factor<kFourth>(cache.kernel[k], m);
          xx += f * (ri.xx + rj.xx), xy += f * (ri.xy + rj.xy), yy += f * (ri.yy + rj.yy);
        }
        const Vec2& g = cache.gradient[k];
        const Vec2 t(xx * g.x() + xy * g.y(), xy * g.x() + yy * g.y());  // P_ij grad_i W
        const double pi =
            viscosity_term(xi - p.position[j], vi - p.velocity[j], rho_i + p.density[j], v);
        const Vec2 pig = pi * g;
        const double mj = p.mass[j];
        a_internal += mj * t;
        a_viscous -= mj * pig;
        if (j >= soil) continue;  // base and ghosts carry no momentum equation
        // Pair (j, i): P is symmetric, grad_j W = -grad_i W, Pi_ji = Pi_ij.
        const bool same = j < end;
        (same ? sums.same_internal : sums.next_internal)[j] -= mi * t;
        (same ? sums.same_viscous : sums.next_viscous)[j] += mi * pig;
      }
      // Every i' < i of this block has added to same[i] by now.
      sums.same_internal[i] = a_internal + sums.same_internal[i];
      sums.same_viscous[i] = a_viscous + sums.same_viscous[i];
    }
  }
}

}  // namespace

void compute_stress_accelerations(const Particles& p, const NeighbourList& list,
                                  const PairCache& cache, const MomentumParameters& m,
                                  std::vector<Vec2>& internal, std::vector<Vec2>& viscous,
                                  int threads) {
  internal.resize(p.soil);
  viscous.resize(p.soil);
  cache.scaled_stress.resize(p.size());
  cache.scaled_artificial.resize(p.size());
  HalfPairSums& sums = cache.half_pair_sums;
  for (auto* sum :
       {&sums.same_internal, &sums.same_viscous, &sums.next_internal, &sums.next_viscous})
    sum->resize(p.soil);
  const std::size_t block = cache.block;
  const bool fourth = m.artificial_exponent == 4.0;
  const auto soil = static_cast<long>(p.soil);
#pragma omp parallel num_threads(threads)
  {
    scale_stresses(p, cache);
    if (!m.artificial_stress)
      momentum_half_pairs<false, false>(p, list, cache, m, sums, block);
    else if (fourth)
      momentum_half_pairs<true, true>(p, list, cache, m, sums, block);
    else
      momentum_half_pairs<true, false>(p, list, cache, m, sums, block);
#pragma omp for schedule(static)
    for (long q = 0; q < soil; ++q) {
      const auto i = static_cast<std::size_t>(q);
      internal[i] = sums.same_internal[i] + sums.next_internal[i];
      viscous[i] = sums.same_viscous[i] + sums.next_viscous[i];
    }
  }
}

}  // namespace slopesph
