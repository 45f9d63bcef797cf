#include "solver/csph.h"

#include <algorithm>
#include <cmath>

#include <Eigen/LU>

namespace slopesph {

CsphCorrection csph_correction(const Eigen::Matrix2d& moment) {
  const double det = moment.determinant();
  if (!std::isfinite(det) || std::abs(det) < kCsphMinDeterminant)
    return {Eigen::Matrix2d::Identity(), true};
  return {moment.inverse(), false};
}

namespace {

// Adds pair terms of soil particles in blocks (see HalfPairSums in forces.h); called inside a
// parallel region.
void gradient_half_pairs(const Particles& p, const NeighbourList& list, const PairCache& c,
                         std::size_t block) {
  const std::size_t soil = p.soil;
  const auto blocks = static_cast<long>((soil + block - 1) / block);
#pragma omp for schedule(static)
  for (long b = 0; b < blocks; ++b) {
    const std::size_t first = static_cast<std::size_t>(b) * block;
    const std::size_t end = std::min(first + block, soil);
    const Eigen::Matrix2d zero = Eigen::Matrix2d::Zero();
    clear_block(c.same_moment, c.next_moment, first, end, block, soil, zero);
    clear_block(c.same_raw, c.next_raw, first, end, block, soil, zero);
    for (std::size_t i = first; i < end; ++i) {
      Eigen::Matrix2d moment = Eigen::Matrix2d::Zero(), raw = Eigen::Matrix2d::Zero();
      const Vec2 xi = p.position[i], vi = p.velocity[i];
      const double vol_i = c.volume[i];
      for (std::uint32_t k = list.upper[i]; k < list.offsets[i + 1]; ++k) {
        const std::uint32_t j = list.indices[k];
        const Vec2& g = c.gradient[k];
        // (x_j - x_i) (x) g_ij and (v_j - v_i) (x) g_ij; for j: (x_i - x_j) (x) g_ji, the same.
        const Eigen::Matrix2d dx = (p.position[j] - xi) * g.transpose();
        const Eigen::Matrix2d dv = (p.velocity[j] - vi) * g.transpose();
        moment.noalias() += c.volume[j] * dx;
        raw.noalias() += c.volume[j] * dv;
        if (j >= soil) continue;
        const bool same = j < end;
        (same ? c.same_moment : c.next_moment)[j].noalias() += vol_i * dx;
        (same ? c.same_raw : c.next_raw)[j].noalias() += vol_i * dv;
      }
      c.same_moment[i] = moment + c.same_moment[i];
      c.same_raw[i] = raw + c.same_raw[i];
    }
  }
}

}  // namespace

long compute_velocity_gradients(const Particles& p, const NeighbourList& list, const PairCache& c,
                                std::vector<Eigen::Matrix2d>& gradients, int threads) {
  gradients.resize(p.soil);
  c.volume.resize(p.size());
  for (auto* sum : {&c.same_moment, &c.same_raw, &c.next_moment, &c.next_raw}) sum->resize(p.soil);
  const std::size_t block = c.block;
  const auto all = static_cast<long>(p.size());
  const auto soil = static_cast<long>(p.soil);
  long fallbacks = 0;
#pragma omp parallel num_threads(threads)
  {
#pragma omp for schedule(static)
    for (long q = 0; q < all; ++q) {
      const auto j = static_cast<std::size_t>(q);
      c.volume[j] = p.mass[j] / p.density[j];
    }
    gradient_half_pairs(p, list, c, block);
#pragma omp for schedule(static) reduction(+ : fallbacks)
    for (long q = 0; q < soil; ++q) {
      const auto i = static_cast<std::size_t>(q);
      const CsphCorrection correction = csph_correction(c.same_moment[i] + c.next_moment[i]);
      fallbacks += correction.fallback ? 1 : 0;
      gradients[i].noalias() = (c.same_raw[i] + c.next_raw[i]) * correction.inverse;
    }
  }
  return fallbacks;
}

}  // namespace slopesph
