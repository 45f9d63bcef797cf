#include "solver/forces.h"

#include <algorithm>
#include <cmath>

#include "solver/csph.h"
#include "solver/materials.h"
#include "solver/internal/pair_scratch.h"
#include "solver/internal/pair_terms.h"
#include "solver/internal/stress_terms.h"

namespace slopesph {

namespace {

// The factors of receiver i's entries, one by one.
void receiver_factors(const double* x, const NeighbourList& list, const SplinePair& spline,
                      std::size_t i, double* factor) {
  for (std::uint32_t k = list.upper[i]; k < list.offsets[i + 1]; ++k) {
    const std::uint32_t j = list.indices[k];
    const double dx = x[2 * i] - x[2 * j], dy = x[2 * i + 1] - x[2 * j + 1];
    factor[k] = spline.gradient_factor(root(dx * dx + dy * dy));
  }
}

// The factors of a regular group (half_pairs.h): entry q of receiver i + l is (i + l, j_q + l), so
// each entry's eight separations come from contiguous positions, with no gathers.
void group_factors(const double* x, const NeighbourList& list, const SplinePair& spline,
                   std::size_t i, std::uint32_t count, double* factor) {
  Lanes xi, yi;
  load_pairs(x + 2 * i, xi, yi);
  const std::uint32_t first = list.upper[i];
  for (std::uint32_t q = 0; q < count; ++q) {
    Lanes xj, yj;
    load_pairs(x + 2 * std::size_t{list.indices[first + q]}, xj, yj);
    const Lanes dx = xi - xj, dy = yi - yj;
    const Lanes f = spline.gradient_factor(root(dx * dx + dy * dy));
    for (std::uint32_t l = 0; l < kGroup; ++l) factor[first + l * count + q] = f[l];
  }
}

// The first receiver at or after `first` that no group starting before `first` covers: a thread
// whose range begins inside a group leaves it to the thread where it starts.
std::size_t after_covering_group(const NeighbourList& list, std::size_t first) {
  std::size_t start = first;
  for (std::size_t s = first >= kGroup ? first - kGroup + 1 : 0; s < first; ++s)
    if (list.groups[s] != 0) start = std::max(start, s + kGroup);
  return start;
}

}  // namespace

void prepare_pair_cache(const Particles& p, const NeighbourList& list, PairCache& cache,
                        int threads) {
  cache.gradient_factor.resize(list.pair_count());
  cache.block = list.span_receivers == p.soil ? list.span : pair_index_span(list, p.soil);
  cache.kernel_balance.adapt(threads);
}

// Receiver by receiver, each regular group of the list's schedule as eight lanes. Each factor is a
// function of its pair alone (the group or one-by-one form fixed by the list), so the split
// between threads changes no result.
void fill_pair_cache(const Particles& p, const NeighbourList& list,
                     const CubicSplineKernel& kernel, PairCache& cache) {
  const SplinePair spline(kernel);
  const double* x = p.position.data()->data();
  double* factor = cache.gradient_factor.data();
  const std::size_t receivers = std::min(p.soil, list.query_count());
  const bool scheduled = list.groups.size() == receivers;
  const double start = omp_get_wtime();
  const auto [first, end] = cache.kernel_balance.my_range(receivers);
  for (std::size_t i = scheduled ? after_covering_group(list, first) : first; i < end;) {
    if (const std::uint32_t count = scheduled ? list.groups[i] : 0) {
      group_factors(x, list, spline, i, count, factor);
      i += kGroup;
    } else {
      receiver_factors(x, list, spline, i, factor);
      ++i;
    }
  }
  cache.kernel_balance.record(omp_get_wtime() - start);
}

void compute_pair_cache(const Particles& p, const NeighbourList& list,
                        const CubicSplineKernel& kernel, PairCache& cache, int threads) {
  prepare_pair_cache(p, list, cache, threads);
#pragma omp parallel num_threads(threads)
  fill_pair_cache(p, list, kernel, cache);
}

MomentumParameters momentum_parameters(const Scenario& s) {
  const double dp = s.discretization.particle_spacing;
  const CubicSplineKernel kernel(dp * s.discretization.smoothing_length_ratio);
  const ArtificialViscosity& av = s.artificial_viscosity;
  const ArtificialStress& as = s.artificial_stress;
  // One c for every pair: with several soils the fastest, which gives a slower soil's pairs
  // more linear viscosity (by c_max / c) than their own c would.
  return {kernel.h(),  fastest_p_wave_speed(s), av.alpha, av.beta, av.eta, as.enabled,
          as.exponent, kernel.value(dp)};
}

Stress artificial_stress(const Stress& s, double density, double coefficient) {
  return artificial_stress_of(s, mohr_circle<double>(s), density, coefficient);
}

void PairScratchDeleter::operator()(PairScratch* scratch) const { delete scratch; }

PairScratchPtr make_pair_scratch() { return PairScratchPtr(new PairScratch); }

MomentumAccelerations momentum_accelerations(const PairScratch& scratch, std::size_t i,
                                             double density, bool artificial_stress) {
  PairSum t;
  scratch.sums.total(i, t);
  // The sums are volume weighted (forces.h): a_i is the sum over rho_i.
  const double per_density = 1.0 / density;
  // Lanes 4-5 repeat lanes 0-1 when the artificial stress is off (momentum_pairs.cc).
  const Vec2 artificial =
      artificial_stress ? Vec2(Vec2(t.v[4], t.v[5]) * per_density) : Vec2(Vec2::Zero());
  return {Vec2(t.v[0], t.v[1]) * per_density, Vec2(t.v[2], t.v[3]) * per_density, artificial};
}

void size_momentum_columns(const Particles& p, MomentumColumns& c) {
  for (auto* column : {&c.density, &c.volume, &c.sxx, &c.sxy, &c.syx, &c.syy})
    column->resize(p.size());
  c.tensile.resize(p.size());
}

void prepare_momentum_sums(const Particles& p, PairScratch& scratch, int threads) {
  scratch.momentum_balance.adapt(threads);
  scratch.sums.resize(p.soil);
}

void compute_stress_accelerations(const Particles& p, const NeighbourList& list,
                                  const PairCache& cache, const MomentumParameters& m,
                                  PairScratch& scratch, MomentumColumns& columns,
                                  std::vector<Vec2>& internal, std::vector<Vec2>& viscous,
                                  int threads) {
  internal.resize(p.soil);
  viscous.resize(p.soil);
  size_momentum_columns(p, columns);
  prepare_momentum_sums(p, scratch, threads);
  const auto soil = static_cast<long>(p.soil);
#pragma omp parallel num_threads(threads)
  {
    pack_momentum_columns(p, columns, 0);
    accumulate_momentum_sums(p, list, cache, columns, m, scratch);
#pragma omp for schedule(static)
    for (long q = 0; q < soil; ++q) {
      const auto i = static_cast<std::size_t>(q);
      const MomentumAccelerations a =
          momentum_accelerations(scratch, i, p.density[i], m.artificial_stress);
      internal[i] = a.internal();
      viscous[i] = a.viscous;
    }
  }
}

void compute_stress_accelerations(const Particles& p, const NeighbourList& list,
                                  const PairCache& cache, const MomentumParameters& m,
                                  std::vector<Vec2>& internal, std::vector<Vec2>& viscous,
                                  int threads) {
  PairScratch scratch;
  MomentumColumns columns;
  compute_stress_accelerations(p, list, cache, m, scratch, columns, internal, viscous, threads);
}

}  // namespace slopesph
