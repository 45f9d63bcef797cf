#include "solver/forces.h"

#include <algorithm>
#include <cmath>

#include "solver/csph.h"
#include "solver/elasticity.h"
#include "solver/pair_terms.h"
#include "solver/stress_terms.h"

namespace slopesph {

// One flat loop over the entries of the receivers (soil queries), which are contiguous in the list:
// no branches and no dependences between iterations, so the compiler vectorises it, sqrt and
// division included. Entries of the base queries are not needed (the base stress evaluates its
// own weights). In a full list the receivers' entries j < i are filled too, harmlessly.
void compute_pair_cache(const Particles& p, const NeighbourList& list,
                        const CubicSplineKernel& kernel, PairCache& cache, int threads) {
  cache.gradient_factor.resize(list.pair_count());
  cache.block = list.span_receivers == p.soil ? list.span : pair_index_span(list, p.soil);
  const SplinePair spline(kernel);
  const double* x = p.position.data()->data();
  const std::uint32_t* owner = list.owner.data();
  const std::uint32_t* indices = list.indices.data();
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
      factor[k] = spline.gradient_factor(std::sqrt(dx * dx + dy * dy));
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
  return artificial_stress_of(s, mohr_circle<double>(s), density, coefficient);
}

void prepare_momentum_sums(const Particles& p, const PairCache& cache, int threads) {
  cache.momentum_balance.adapt(threads);
  MomentumColumns& c = cache.momentum;
  for (auto* column : {&c.density, &c.sxx, &c.sxy, &c.syy}) column->resize(p.size());
  c.tensile.resize(p.size());
  cache.sums.resize(p.soil);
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
      PairSum total;
      cache.sums.total(i, total);
      internal[i] = Vec2(total.v[0], total.v[1]);
      viscous[i] = Vec2(total.v[2], total.v[3]);
    }
  }
}

}  // namespace slopesph
