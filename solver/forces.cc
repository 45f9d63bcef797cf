#include "solver/forces.h"

#include <cmath>

#include "solver/csph.h"
#include "solver/elasticity.h"

namespace slopesph {

// Each pair is evaluated once, from its lower index; its partner entry gets the same kernel value
// and the opposite gradient (grad_j W(x_j - x_i) = -grad_i W(x_i - x_j)), bitwise.
void compute_pair_cache(const Particles& p, const NeighbourList& list,
                        const CubicSplineKernel& kernel, PairCache& cache, int threads) {
  cache.kernel.resize(list.pair_count());
  cache.gradient.resize(list.pair_count());
  const auto queries = static_cast<long>(list.query_count());
#pragma omp parallel for num_threads(threads) schedule(static)
  for (long q = 0; q < queries; ++q) {
    const auto i = static_cast<std::size_t>(q);
    for (std::uint32_t k = list.upper[i]; k < list.offsets[i + 1]; ++k) {
      const Vec2 xij = p.position[i] - p.position[list.indices[k]];
      const double r = xij.norm();
      const double w = kernel.value(r);
      const Vec2 g = kernel.gradient(xij, r);
      cache.kernel[k] = w;
      cache.gradient[k] = g;
      const std::uint32_t partner = list.mirror[k];
      if (partner == NeighbourList::kNoMirror) continue;
      cache.kernel[partner] = w;
      cache.gradient[partner] = -g;
    }
  }
}

long compute_velocity_gradients(const Particles& p, const NeighbourList& list,
                                const PairCache& cache, std::vector<Eigen::Matrix2d>& gradients,
                                int threads) {
  gradients.resize(p.soil);
  long fallbacks = 0;
  const auto soil = static_cast<long>(p.soil);
#pragma omp parallel for num_threads(threads) schedule(static) reduction(+ : fallbacks)
  for (long q = 0; q < soil; ++q) {
    const auto i = static_cast<std::size_t>(q);
    Eigen::Matrix2d moment = Eigen::Matrix2d::Zero();
    Eigen::Matrix2d raw = Eigen::Matrix2d::Zero();
    for (std::uint32_t k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
      const std::uint32_t j = list.indices[k];
      const double volume = p.mass[j] / p.density[j];
      const Vec2 g = volume * cache.gradient[k];
      moment += (p.position[j] - p.position[i]) * g.transpose();
      raw += (p.velocity[j] - p.velocity[i]) * g.transpose();
    }
    const CsphCorrection correction = csph_correction(moment);
    fallbacks += correction.fallback ? 1 : 0;
    gradients[i] = raw * correction.inverse;
  }
  return fallbacks;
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
  const double radius = std::hypot(half_diff, s.xy);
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

double artificial_stress_factor(double kernel, const MomentumParameters& m) {
  const double f = kernel / m.kernel_at_spacing;
  if (m.artificial_exponent == 4.0) {
    const double f2 = f * f;
    return f2 * f2;
  }
  return std::pow(f, m.artificial_exponent);
}

// Monaghan (1989) Pi_ij (seed eqs. 12-13); zero for separating pairs.
double viscosity_term(const Vec2& xij, const Vec2& vij, double mean_density,
                      const MomentumParameters& m) {
  const double approach = vij.dot(xij);
  if (approach >= 0.0) return 0.0;
  const double h = m.smoothing_length;
  const double mu = h * approach / (xij.squaredNorm() + m.viscosity_eta * m.viscosity_eta * h * h);
  return (-m.viscosity_alpha * m.sound_speed * mu + m.viscosity_beta * mu * mu) / mean_density;
}

}  // namespace

void compute_stress_accelerations(const Particles& p, const NeighbourList& list,
                                  const PairCache& cache, const MomentumParameters& m,
                                  std::vector<Vec2>& internal, std::vector<Vec2>& viscous,
                                  int threads) {
  internal.resize(p.soil);
  viscous.resize(p.soil);
  const auto soil = static_cast<long>(p.soil);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (long q = 0; q < soil; ++q) {
    const auto i = static_cast<std::size_t>(q);
    const double inv_rho2_i = 1.0 / (p.density[i] * p.density[i]);
    const Eigen::Matrix2d si = p.stress[i].in_plane() * inv_rho2_i;
    const Eigen::Matrix2d ri = p.artificial_stress[i].in_plane();
    Vec2 a_internal = Vec2::Zero(), a_viscous = Vec2::Zero();
    for (std::uint32_t k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
      const std::uint32_t j = list.indices[k];
      const Vec2& g = cache.gradient[k];
      const double inv_rho2_j = 1.0 / (p.density[j] * p.density[j]);
      Eigen::Matrix2d pair = si + p.stress[j].in_plane() * inv_rho2_j;
      if (m.artificial_stress) {
        pair +=
            artificial_stress_factor(cache.kernel[k], m) * (ri + p.artificial_stress[j].in_plane());
      }
      a_internal += p.mass[j] * (pair * g);
      const double pi = viscosity_term(p.position[i] - p.position[j], p.velocity[i] - p.velocity[j],
                                       0.5 * (p.density[i] + p.density[j]), m);
      a_viscous -= (p.mass[j] * pi) * g;
    }
    internal[i] = a_internal;
    viscous[i] = a_viscous;
  }
}

}  // namespace slopesph
