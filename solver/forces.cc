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

// One flat loop over the entries of the receivers (soil queries), which are contiguous in the list:
// no branches and no dependences between iterations, so the compiler vectorises it, sqrt and
// division included. Entries of the base queries are not needed (the base stress evaluates its
// own weights). In a full list the receivers' entries j < i are filled too, harmlessly.
void compute_pair_cache(const Particles& p, const NeighbourList& list,
                        const CubicSplineKernel& kernel, PairCache& cache, int threads) {
  cache.kernel.resize(list.pair_count());
  cache.gradient_factor.resize(list.pair_count());
  cache.block = list.span_receivers == p.soil ? list.span : pair_index_span(list, p.soil);
  const SplinePair spline(kernel);
  const double* x = p.position.data()->data();
  const std::uint32_t* owner = list.owner.data();
  const std::uint32_t* indices = list.indices.data();
  double* w = cache.kernel.data();
  double* factor = cache.gradient_factor.data();
  const std::size_t entries = list.offsets[std::min(p.soil, list.query_count())];
  cache.kernel_balance.adapt(threads);
#pragma omp parallel num_threads(threads)
  {
    const double start = omp_get_wtime();
    const auto [begin, end] = cache.kernel_balance.my_range(entries);
#pragma omp simd
    for (std::size_t k = begin; k < end; ++k) {
      const std::size_t i = owner[k], j = indices[k];
      const double dx = x[2 * i] - x[2 * j], dy = x[2 * i + 1] - x[2 * j + 1];
      spline.evaluate(std::sqrt(dx * dx + dy * dy), w[k], factor[k]);
    }
    cache.kernel_balance.record(omp_get_wtime() - start);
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

// Called inside a parallel region, after the arrays were sized.
// `tensile[j]`: whether R_j is not zero (R is zero unless a principal stress is tensile).
void pack_momentum_states(const Particles& p, std::vector<ParticleLanes>& lanes,
                          std::vector<std::uint8_t>& tensile) {
  const auto all = static_cast<long>(p.size());
#pragma omp for schedule(static)
  for (long q = 0; q < all; ++q) {
    const auto j = static_cast<std::size_t>(q);
    const double rho = p.density[j];
    const Stress& r = p.artificial_stress[j];
    const Stress& sigma = p.stress[j];
    const double per_rho2 = 1.0 / (rho * rho);
    lanes[j].lanes = Lanes{
        0.0, 0.0, 0.0, 0.0, rho, sigma.xx * per_rho2, sigma.xy * per_rho2, sigma.yy * per_rho2};
    tensile[j] = r.xx != 0.0 || r.xy != 0.0 || r.yy != 0.0;
  }
}

// f^n of Gray et al. (2001), f = W_ij / W(dp); n = 4 (the default) without pow.
template <bool kFourth>
double artificial_stress_factor(double f, const MomentumParameters& m) {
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

// Pi_ij without a branch and with one division: mu = h min(v_ij . x_ij, 0) / (r^2 + phi^2) is zero
// for separating pairs; Pi = (-alpha c mu + beta mu^2) / rho_mean, rho_mean = (rho_i + rho_j) / 2,
// written over the common denominator (r^2 + phi^2)^2 (rho_i + rho_j).
double viscosity_term(double approach, double r2, double density_sum, const Viscosity& v) {
  const double h_approach = v.h * std::min(approach, 0.0);
  const double d = r2 + v.phi2;
  return 2.0 * h_approach * (v.beta * h_approach - v.alpha_c * d) / (d * d * density_sum);
}

// R_i + R_j (already / rho^2) onto the stress lanes of the momentum packing.
Lanes artificial_stress_sum(const Stress& ri, const Stress& rj) {
  return Lanes{0.0, 0.0, 0.0, 0.0, 0.0, ri.xx + rj.xx, ri.xy + rj.xy, ri.yy + rj.yy};
}

// With s = lanes_i + lanes_j, P = s's stress lanes (+ f^n (R_i + R_j)) and g = F x_ij, the pair's
// terms (P g, -Pi g) are g_x (Pxx, Pxy, -Pi, 0) + g_y (Pxy, Pyy, 0, -Pi): two shuffles and two
// vector products, then one vector product-add per end into four-lane sums. The index 8 of a
// shuffle is -Pi_ij, 9 a zero.
template <bool kArtificial, bool kFourth>
void momentum_half_pairs(const Particles& p, const NeighbourList& list, const PairCache& cache,
                         const MomentumParameters& m) {
  const Viscosity v{m.smoothing_length, m.viscosity_alpha * m.sound_speed, m.viscosity_beta,
                    m.viscosity_eta * m.viscosity_eta * m.smoothing_length * m.smoothing_length};
  const ParticleLanes* lanes = cache.lanes.data();
  const std::uint8_t* tensile = cache.tensile.data();
  const double* mass = p.mass.data();
  const Vec2* x = p.position.data();
  const Vec2* u = p.velocity.data();
  const Stress* r = p.artificial_stress.data();
  const double* kernel = cache.kernel.data();
  const double* factor = cache.gradient_factor.data();
  const std::uint32_t* indices = list.indices.data();
  const double per_kernel_at_spacing = 1.0 / m.kernel_at_spacing;
  for_each_receiver_half_pairs(
      list, p.soil, cache.block, cache.momentum_sums, cache.momentum_balance,
      [=](std::size_t i, std::uint32_t begin, std::uint32_t end,
          const PartnerSums<MomentumSum>& partners, MomentumSum& own) {
        const Lanes a = lanes[i].lanes;
        const double mass_i = mass[i];
        const bool tensile_i = tensile[i] != 0;
        const double xi = x[i].x(), yi = x[i].y(), ui = u[i].x(), vi = u[i].y();
        Lanes4 sum = own.v;
        for (std::uint32_t k = begin; k < end; ++k) {
          const std::uint32_t j = indices[k];
          const Lanes b = lanes[j].lanes;
          Lanes s = a + b;
          // Most of a slope is in compression, where R_i + R_j = 0: skip the term there.
          if (kArtificial && (tensile_i || tensile[j] != 0)) {
            const double f =
                artificial_stress_factor<kFourth>(kernel[k] * per_kernel_at_spacing, m);
            s += f * artificial_stress_sum(r[i], r[j]);
          }
          const double dx = xi - x[j].x(), dy = yi - x[j].y();  // x_ij
          const double approach = (ui - u[j].x()) * dx + (vi - u[j].y()) * dy;
          const double pi = viscosity_term(approach, dx * dx + dy * dy, s[kDensityLane], v);
          const Lanes minus_pi = {-pi};
          const Lanes4 terms = (factor[k] * dx) * __builtin_shufflevector(s, minus_pi, 5, 6, 8, 9) +
                               (factor[k] * dy) * __builtin_shufflevector(s, minus_pi, 6, 7, 9, 8);
          sum += mass[j] * terms;
          // Pair (j, i): P is symmetric, grad_j W = -grad_i W, Pi_ji = Pi_ij. The base and ghosts
          // carry no momentum equation.
          if (MomentumSum* partner = partners.of(j)) partner->v -= mass_i * terms;
        }
        own.v = sum;
      });
}

}  // namespace

void prepare_momentum_sums(const Particles& p, const PairCache& cache, int threads) {
  cache.momentum_balance.adapt(threads);
  cache.lanes.resize(p.size());
  cache.tensile.resize(p.size());
  cache.momentum_sums.resize(p.soil);
}

void accumulate_momentum_sums(const Particles& p, const NeighbourList& list, const PairCache& cache,
                              const MomentumParameters& m) {
  pack_momentum_states(p, cache.lanes, cache.tensile);
  if (!m.artificial_stress)
    momentum_half_pairs<false, false>(p, list, cache, m);
  else if (m.artificial_exponent == 4.0)
    momentum_half_pairs<true, true>(p, list, cache, m);
  else
    momentum_half_pairs<true, false>(p, list, cache, m);
}

void compute_stress_accelerations(const Particles& p, const NeighbourList& list,
                                  const PairCache& cache, const MomentumParameters& m,
                                  std::vector<Vec2>& internal, std::vector<Vec2>& viscous,
                                  int threads) {
  internal.resize(p.soil);
  viscous.resize(p.soil);
  prepare_momentum_sums(p, cache, threads);
  const auto soil = static_cast<long>(p.soil);
#pragma omp parallel num_threads(threads)
  {
    accumulate_momentum_sums(p, list, cache, m);
#pragma omp for schedule(static)
    for (long q = 0; q < soil; ++q) {
      const auto i = static_cast<std::size_t>(q);
      MomentumSum total;
      cache.momentum_sums.total(i, total);
      internal[i] = Vec2(total.v[0], total.v[1]);
      viscous[i] = Vec2(total.v[2], total.v[3]);
    }
  }
}

}  // namespace slopesph
