#include "solver/csph.h"

#include <algorithm>
#include <cmath>

#include "solver/internal/csph_terms.h"
#include "solver/internal/pair_scratch.h"

namespace slopesph {

CsphCorrection csph_correction(const Eigen::Matrix2d& moment) {
  const CsphInverse<double> m = csph_inverse(moment(0, 0), moment(0, 1), moment(1, 1));
  Eigen::Matrix2d inverse;
  inverse << m.xx, m.xy, m.xy, m.yy;
  return {inverse, m.fallback};
}

namespace {

// Called inside a parallel region, after the array was sized.
void pack_gradient_states(const Particles& p, std::vector<GradientState>& state) {
  const auto all = static_cast<long>(p.size());
#pragma omp for schedule(static)
  for (long q = 0; q < all; ++q) {
    const auto j = static_cast<std::size_t>(q);
    state[j].lanes = Lanes{p.position[j].x(), p.position[j].y(), p.velocity[j].x(),
                           p.velocity[j].y(), p.mass[j] / p.density[j]};
  }
}

// Sums of M (xx, xy, yy: symmetric, since g_ij is parallel to x_i - x_j) and of the raw
// gradient (xx, xy, yx, yy) in PairSum slots 0-2 and 3-6, volume weighted. For j the pair factor
// is the same: (x_i - x_j) (x) g_ji = (x_j - x_i) (x) g_ij, weighted by V_i instead of V_j.
// With d = state_j - state_i = (dx, dy, dvx, dvy, ...) and g_ij = -F (dx, dy), the seven terms
// are -F (dx dx, dx dy, dy dy, dvx dx, dvx dy, dvy dx, dvy dy): two lane shuffles of d and two
// vector products, then one vector add per end (lane 7 pairs the zero padding with itself).
void gradient_half_pairs(const Particles& p, const NeighbourList& list, const PairCache& c,
                         PairScratch& scratch) {
  const GradientState* st = scratch.gradient_state.data();
  const double* factor = c.gradient_factor.data();
  const LaneIndex rows = {0, 0, 1, 2, 2, 3, 3, 7}, columns = {0, 1, 1, 0, 1, 0, 1, 7};
  for_each_half_pair(
      list, p.soil, c.block, scratch.sums, scratch.gradient_balance,
      [&](std::size_t i, std::uint32_t k, std::uint32_t j, PairSum& own, PairSum* partner) {
        const Lanes d = st[j].lanes - st[i].lanes;
        const Lanes terms = __builtin_shuffle(d, rows) * __builtin_shuffle(d, columns) * -factor[k];
        own.v += st[j].lanes[kVolumeLane] * terms;
        if (partner) partner->v += st[i].lanes[kVolumeLane] * terms;
      });
}

}  // namespace

void prepare_gradient_sums(const Particles& p, PairScratch& scratch, int threads) {
  scratch.gradient_balance.adapt(threads);
  scratch.gradient_state.resize(p.size());
  scratch.sums.resize(p.soil);
}

void accumulate_gradient_sums(const Particles& p, const NeighbourList& list, const PairCache& c,
                              PairScratch& scratch) {
  pack_gradient_states(p, scratch.gradient_state);
  gradient_half_pairs(p, list, c, scratch);
}

CsphCorrection corrected_gradient(const PairScratch& scratch, std::size_t i,
                                  Eigen::Matrix2d& gradient) {
  PairSum t;
  scratch.sums.total(i, t);
  Eigen::Matrix2d moment, raw;
  moment << t.v[0], t.v[1], t.v[1], t.v[2];
  raw << t.v[3], t.v[4], t.v[5], t.v[6];
  const CsphCorrection correction = csph_correction(moment);
  gradient.noalias() = raw * correction.inverse;
  return correction;
}

GradientCorrection gradient_correction(const CsphCorrection& c) {
  return {c.inverse(0, 0), c.inverse(0, 1), c.inverse(1, 1)};
}

long compute_velocity_gradients(Particles& p, const NeighbourList& list, const PairCache& c,
                                PairScratch& scratch, std::vector<Eigen::Matrix2d>& gradients,
                                int threads) {
  gradients.resize(p.soil);
  prepare_gradient_sums(p, scratch, threads);
  const auto soil = static_cast<long>(p.soil);
  long fallbacks = 0;
#pragma omp parallel num_threads(threads)
  {
    accumulate_gradient_sums(p, list, c, scratch);
#pragma omp for schedule(static) reduction(+ : fallbacks)
    for (long q = 0; q < soil; ++q) {
      const auto i = static_cast<std::size_t>(q);
      const CsphCorrection correction = corrected_gradient(scratch, i, gradients[i]);
      p.correction[i] = gradient_correction(correction);
      fallbacks += correction.fallback ? 1 : 0;
    }
  }
  return fallbacks;
}

long compute_velocity_gradients(Particles& p, const NeighbourList& list, const PairCache& c,
                                std::vector<Eigen::Matrix2d>& gradients, int threads) {
  PairScratch scratch;
  return compute_velocity_gradients(p, list, c, scratch, gradients, threads);
}

}  // namespace slopesph
