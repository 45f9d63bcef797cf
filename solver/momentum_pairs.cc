// The momentum pair loop: seed eq. 7 in its energy-conjugate corrected form (forces.h: V_j (T_i +
// T_j) with T = sigma C, the sum over rho_i the acceleration), Monaghan (1989) artificial viscosity
// (seed eqs. 12-14) and the artificial stress of Gray, Monaghan & Swift (2001). Each pair is
// visited once and adds to both ends (half_pairs.h). A regular group of eight receivers (a
// stretch of a lattice row, most of a slope) runs as one vector per neighbour offset, all
// partner quantities contiguous loads; the other receivers run one by one through the same pair
// formula.
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "solver/forces.h"
#include "solver/internal/lanes.h"
#include "solver/internal/pair_scratch.h"
#include "solver/internal/pair_terms.h"
#include "solver/internal/stress_terms.h"

namespace slopesph {

namespace {

// What a pair reads: the packed columns, positions and velocities (x, y interleaved), volumes, R.
struct MomentumInputs {
  const double *x, *u, *volume, *density, *sxx, *sxy, *syx, *syy;
  const Stress* r;
  const std::uint8_t* tensile;
  SplinePair spline;
  Viscosity viscosity;
  double per_kernel_at_spacing;  // m^2
  MomentumParameters parameters;

  MomentumInputs(const Particles& p, const MomentumColumns& c, const MomentumParameters& m)
      : x(p.position.data()->data()),
        u(p.velocity.data()->data()),
        volume(c.volume.data()),
        density(c.density.data()),
        sxx(c.sxx.data()),
        sxy(c.sxy.data()),
        syx(c.syx.data()),
        syy(c.syy.data()),
        r(p.artificial_stress.data()),
        tensile(c.tensile.data()),
        spline(CubicSplineKernel(m.smoothing_length)),
        viscosity(m),
        per_kernel_at_spacing(1.0 / m.kernel_at_spacing),
        parameters(m) {}
};

// A particle's quantities in a pair, for one pair (T = double) or for the eight lanes of a group
// entry (T = Lanes, particle j0 + l in lane l).
template <typename T>
struct PairState {
  T x, y, u, v, volume, density, sxx, sxy, syx, syy;
};

// Particle j's quantities (T = double), or those of j .. j + 7 in lanes (T = Lanes).
// Inlined: a call would return the state through memory.
template <typename T>
[[gnu::always_inline]] inline PairState<T> state_of(const MomentumInputs& in, std::size_t j) {
  if constexpr (std::is_same_v<T, double>) {
    return {in.x[2 * j], in.x[2 * j + 1], in.u[2 * j], in.u[2 * j + 1], in.volume[j],
            in.density[j], in.sxx[j], in.sxy[j], in.syx[j], in.syy[j]};
  } else {
    PairState<Lanes> s;
    load_pairs(in.x + 2 * j, s.x, s.y);
    load_pairs(in.u + 2 * j, s.u, s.v);
    s.volume = load(in.volume + j);
    s.density = load(in.density + j);
    s.sxx = load(in.sxx + j);
    s.sxy = load(in.sxy + j);
    s.syx = load(in.syx + j);
    s.syy = load(in.syy + j);
    return s;
  }
}

// The artificial stresses R (xx, xy, yy) of one particle or of a group entry's eight.
template <typename T>
struct ArtificialState {
  T xx, xy, yy;
};

template <typename T>
ArtificialState<T> artificial_of(const MomentumInputs& in, std::size_t j) {
  if constexpr (std::is_same_v<T, double>) {
    return {in.r[j].xx, in.r[j].xy, in.r[j].yy};
  } else {
    ArtificialState<Lanes> r;
    for (std::size_t l = 0; l < kGroup; ++l) {
      const Stress& s = in.r[j + l];
      r.xx[l] = s.xx, r.xy[l] = s.xy, r.yy[l] = s.yy;
    }
    return r;
  }
}

// A pair's terms per unit partner volume (times rho_i, the receiver's acceleration): stress,
// viscosity and artificial stress (zero unless kArtificial), kept apart for the energy budget
// (observer.h).
template <typename T>
struct Terms {
  T internal_x, internal_y, viscous_x, viscous_y, artificial_x, artificial_y;
};

// Seed eq. 7 (eq. 14 with the viscosity) for one pair. The seed writes -m_j (sigma_i / rho_i^2 +
// sigma_j / rho_j^2) dW^ij / dx with its own derivative convention; here, tension positive and
// g = grad_i W(x_i - x_j) pointing from i toward j, the stress term is +m_j P g, so a compressed
// pair (P negative) pushes i away from j.
// The pair's terms (P g, -rho_i rho_j Pi g, rho_i rho_j f^n (R_i + R_j) g), with P = T_i + T_j,
// T = sigma C (forces.h), and g = F x_ij = grad_i W, for one pair or for a group entry's eight at
// once (one formula for both). The kernel comes from the separation here rather than from the pair cache:
// a few vector operations, cheaper than loading it. With R_i + R_j = 0 (compression, most of a
// slope) the artificial term is exactly zero, so running it for a pair that does not need it
// changes nothing.
template <bool kArtificial, bool kFourth, typename T>
[[gnu::always_inline]] inline Terms<T> pair_terms(const PairState<T>& a, const PairState<T>& b,
                                                  const ArtificialState<T>* ra,
                                                  const ArtificialState<T>* rb,
                                                  const MomentumInputs& in) {
  const T dx = a.x - b.x, dy = a.y - b.y;  // x_ij
  const T r2 = dx * dx + dy * dy;
  const T r = root(r2);
  const T factor = in.spline.gradient_factor(r);
  const T sxx = a.sxx + b.sxx, sxy = a.sxy + b.sxy, syx = a.syx + b.syx, syy = a.syy + b.syy;
  const T approach = (a.u - b.u) * dx + (a.v - b.v) * dy;
  // The viscosity and the artificial stress keep their mass form (forces.h).
  const T densities = a.density * b.density;
  const T pi = densities * viscosity_term(approach, r2, a.density + b.density, in.viscosity);
  const T gx = factor * dx, gy = factor * dy;
  Terms<T> t{gx * sxx + gy * sxy, gx * syx + gy * syy, -pi * gx, -pi * gy, T{}, T{}};
  if constexpr (kArtificial) {
    const T w = in.spline.value(r);
    const T f = artificial_stress_factor<kFourth>(w * in.per_kernel_at_spacing, in.parameters);
    const T fd = f * densities;
    const T rxx = fd * (ra->xx + rb->xx), rxy = fd * (ra->xy + rb->xy), ryy = fd * (ra->yy + rb->yy);
    t.artificial_x = gx * rxx + gy * rxy;
    t.artificial_y = gx * rxy + gy * ryy;
  }
  return t;
}

// The sums' lanes (PairSum): stress 0-1, viscosity 2-3, artificial stress 4-5
// (momentum_accelerations).
inline Lanes as_lanes(const Terms<double>& t) {
  return Lanes{t.internal_x,   t.internal_y,   t.viscous_x, t.viscous_y,
               t.artificial_x, t.artificial_y, 0.0,         0.0};
}

// One receiver's pairs. Pair (j, i): P is the same, grad_j W = -grad_i W, Pi_ji = Pi_ij. The
// base and ghosts carry no momentum equation.
template <bool kArtificial, bool kFourth>
void receiver_pairs(const MomentumInputs& in, const std::uint32_t* indices, std::size_t i,
                    std::uint32_t begin, std::uint32_t end, const PartnerSums& partners,
                    PairSum& own) {
  const PairState<double> a = state_of<double>(in, i);
  const ArtificialState<double> ra = artificial_of<double>(in, i);
  const bool tensile_i = in.tensile[i] != 0;
  Lanes sum = own.v;
  for (std::uint32_t k = begin; k < end; ++k) {
    const std::uint32_t j = indices[k];
    const PairState<double> b = state_of<double>(in, j);
    Terms<double> t;
    // Most of a slope is in compression, where R_i + R_j = 0: skip the term there.
    if (kArtificial && (tensile_i || in.tensile[j] != 0)) {
      const ArtificialState<double> rb = artificial_of<double>(in, j);
      t = pair_terms<true, kFourth, double>(a, b, &ra, &rb, in);
    } else {
      t = pair_terms<false, kFourth, double>(a, b, nullptr, nullptr, in);
    }
    const Lanes terms = as_lanes(t);
    sum += b.volume * terms;
    if (PairSum* partner = partners.of(j)) partner->v -= a.volume * terms;
  }
  own.v = sum;
}

// The lane vectors of a group entry as the eight particles' sums (lane l -> sums[l]). Without the
// artificial stress: the four values in lanes 0-3, repeated in lanes 4-7 (which nothing reads
// then); with it, an 8 x 8 transpose puts the artificial terms in lanes 4-5.
template <bool kArtificial>
[[gnu::always_inline]] inline void transpose(const Terms<Lanes>& t, Lanes (&sums)[kGroup]) {
  if constexpr (kArtificial) {
    const Lanes rows[kGroup] = {t.internal_x,   t.internal_y,   t.viscous_x, t.viscous_y,
                                t.artificial_x, t.artificial_y, Lanes{},     Lanes{}};
    transpose8(rows, sums);
    return;
  }
  const LaneIndex low = {0, 8, 1, 9, 2, 10, 3, 11}, high = {4, 12, 5, 13, 6, 14, 7, 15};
  const Lanes internal_low = __builtin_shuffle(t.internal_x, t.internal_y, low);
  const Lanes internal_high = __builtin_shuffle(t.internal_x, t.internal_y, high);
  const Lanes viscous_low = __builtin_shuffle(t.viscous_x, t.viscous_y, low);
  const Lanes viscous_high = __builtin_shuffle(t.viscous_x, t.viscous_y, high);
  for (std::int64_t l = 0; l < 4; ++l) {
    const LaneIndex pick = {2 * l, 2 * l + 1, 8 + 2 * l, 9 + 2 * l,
                            2 * l, 2 * l + 1, 8 + 2 * l, 9 + 2 * l};
    sums[l] = __builtin_shuffle(internal_low, viscous_low, pick);
    sums[l + 4] = __builtin_shuffle(internal_high, viscous_high, pick);
  }
}

// A regular group: receivers i .. i + 7, entry q of receiver i + l being (i + l, j0 + l), all
// eight pairs of an entry as one vector per quantity.
template <bool kArtificial, bool kFourth>
void group_pairs(const MomentumInputs& in, const std::uint32_t* indices, const std::uint32_t* upper,
                 std::size_t i, std::uint32_t count, const PartnerSums& partners, PairSum* own) {
  const PairState<Lanes> a = state_of<Lanes>(in, i);
  std::uint64_t flags_i;  // the eight receivers' tensile flags at once
  std::memcpy(&flags_i, in.tensile + i, sizeof flags_i);
  const bool tensile_i = flags_i != 0;
  const ArtificialState<Lanes> ra =
      kArtificial && tensile_i ? artificial_of<Lanes>(in, i) : ArtificialState<Lanes>{};
  Terms<Lanes> sum{};
  for (std::uint32_t q = 0; q < count; ++q) {
    const std::size_t j0 = indices[upper[i] + q];
    const PairState<Lanes> b = state_of<Lanes>(in, j0);
    std::uint64_t flags;  // the eight partners' tensile flags at once
    std::memcpy(&flags, in.tensile + j0, sizeof flags);
    const bool tensile = tensile_i || flags != 0;
    Terms<Lanes> t;
    if (kArtificial && tensile) {
      const ArtificialState<Lanes> rb = artificial_of<Lanes>(in, j0);
      t = pair_terms<true, kFourth, Lanes>(a, b, &ra, &rb, in);
    } else {
      t = pair_terms<false, kFourth, Lanes>(a, b, nullptr, nullptr, in);
    }
    sum.internal_x += b.volume * t.internal_x;
    sum.internal_y += b.volume * t.internal_y;
    sum.viscous_x += b.volume * t.viscous_x;
    sum.viscous_y += b.volume * t.viscous_y;
    if constexpr (kArtificial) {
      sum.artificial_x += b.volume * t.artificial_x;
      sum.artificial_y += b.volume * t.artificial_y;
    }
    PairSum* partner = partners.of(static_cast<std::uint32_t>(j0));
    if (!partner) continue;
    const Terms<Lanes> scaled = {a.volume * t.internal_x,   a.volume * t.internal_y,
                                 a.volume * t.viscous_x,    a.volume * t.viscous_y,
                                 a.volume * t.artificial_x, a.volume * t.artificial_y};
    // One cache line per partner sum: consecutive entries' partner runs overlap by whole lines,
    // so a store reaches the next entry's load (with half lines it could not be forwarded).
    Lanes pairs[kGroup];
    transpose<kArtificial>(scaled, pairs);
    for (std::size_t l = 0; l < kGroup; ++l) partner[l].v = partner[l].v - pairs[l];
  }
  Lanes pairs[kGroup];
  transpose<kArtificial>(sum, pairs);
  for (std::size_t l = 0; l < kGroup; ++l) own[l].v = pairs[l];
}

template <bool kArtificial, bool kFourth>
void momentum_half_pairs(const Particles& p, const NeighbourList& list, const PairCache& cache,
                         const MomentumColumns& columns, const MomentumParameters& m,
                         PairScratch& scratch) {
  const MomentumInputs in(p, columns, m);
  const std::uint32_t* indices = list.indices.data();
  const std::uint32_t* upper = list.upper.data();
  for_each_receiver_half_pairs(
      list, p.soil, cache.block, scratch.sums, scratch.momentum_balance,
      [&](std::size_t i, std::uint32_t begin, std::uint32_t end, const PartnerSums& partners,
          PairSum& own) {
        receiver_pairs<kArtificial, kFourth>(in, indices, i, begin, end, partners, own);
      },
      [&](std::size_t i, std::uint32_t count, const PartnerSums& partners, PairSum* own) {
        group_pairs<kArtificial, kFourth>(in, indices, upper, i, count, partners, own);
      });
}

// Base particle b's forces over its full list (each pair from b's side; forces.h).
template <bool kArtificial, bool kFourth>
void base_particle_forces(const MomentumInputs& in, const NeighbourList& list, std::size_t b,
                          std::size_t k, BaseForces& out) {
  const PairState<double> a = state_of<double>(in, b);
  const ArtificialState<double> ra = artificial_of<double>(in, b);
  Terms<double> sum{};
  for (std::uint32_t e = list.offsets[b]; e < list.offsets[b + 1]; ++e) {
    const std::uint32_t j = list.indices[e];
    const PairState<double> s = state_of<double>(in, j);
    const ArtificialState<double> rj = artificial_of<double>(in, j);
    const Terms<double> t = pair_terms<kArtificial, kFourth>(a, s, &ra, &rj, in);
    sum.internal_x += s.volume * t.internal_x;
    sum.internal_y += s.volume * t.internal_y;
    sum.viscous_x += s.volume * t.viscous_x;
    sum.viscous_y += s.volume * t.viscous_y;
    sum.artificial_x += s.volume * t.artificial_x;
    sum.artificial_y += s.volume * t.artificial_y;
  }
  out.stress[k] = a.volume * Vec2(sum.internal_x, sum.internal_y);
  out.viscous[k] = a.volume * Vec2(sum.viscous_x, sum.viscous_y);
  out.artificial[k] = a.volume * Vec2(sum.artificial_x, sum.artificial_y);
}

template <bool kArtificial, bool kFourth>
void base_forces_of(const Particles& p, const NeighbourList& list, const MomentumColumns& columns,
                    const MomentumParameters& m, BaseForces& out, int threads) {
  const MomentumInputs in(p, columns, m);
  const auto first = static_cast<long>(p.soil), last = static_cast<long>(p.real);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (long q = first; q < last; ++q) {
    const auto b = static_cast<std::size_t>(q);
    base_particle_forces<kArtificial, kFourth>(in, list, b, b - p.soil, out);
  }
}

}  // namespace

void base_pair_forces(const Particles& p, const NeighbourList& list, const MomentumColumns& columns,
                      const MomentumParameters& m, BaseForces& forces, int threads) {
  const std::size_t count = p.real - p.soil;
  for (auto* part : {&forces.stress, &forces.viscous, &forces.artificial})
    part->assign(count, Vec2::Zero());
  if (!m.artificial_stress)
    base_forces_of<false, false>(p, list, columns, m, forces, threads);
  else if (m.artificial_exponent == 4.0)
    base_forces_of<true, true>(p, list, columns, m, forces, threads);
  else
    base_forces_of<true, false>(p, list, columns, m, forces, threads);
}

// Called inside a parallel region, after the columns were sized: the particles [from, real) from
// their own total stress (effective minus pore pressure), correction and density, then each
// ghost from its source's columns (a mirror across a wall, x -> -x, turns T into Q T Q with
// Q = diag(-1, 1): T_xy and T_yx change sign).
// The tensile flag: whether R_j is not zero (R is zero unless a principal stress is tensile).
namespace {

// Particle j's columns from its own stress, correction and density.
void pack_own_state(const Particles& p, MomentumColumns& c, std::size_t j) {
  const GradientCorrection& k = p.correction[j];
  const CorrectedStress<double> s =
      corrected_stress_of(total_stress_of(p.stress[j], p.pore_pressure[j]), k.xx, k.xy, k.yy);
  c.density[j] = p.density[j];
  c.volume[j] = p.mass[j] / p.density[j];
  c.sxx[j] = s.xx;
  c.sxy[j] = s.xy;
  c.syx[j] = s.yx;
  c.syy[j] = s.yy;
  c.tensile[j] = is_tensile(p.artificial_stress[j]) != 0;
}

}  // namespace

namespace {

// Base particle b's damping stress, beta times its stress rate, into its columns beside its
// stress: T = (sigma + sigma_d) C, as the soil's (stress_update.h).
void add_base_damping(const Particles& p, MomentumColumns& c,
                      const std::vector<Stress>& base_damping, std::size_t b) {
  const GradientCorrection& k = p.correction[b];
  const CorrectedStress<double> s =
      corrected_stress_of(base_damping[b - p.soil], k.xx, k.xy, k.yy);
  c.sxx[b] += s.xx;
  c.sxy[b] += s.xy;
  c.syx[b] += s.yx;
  c.syy[b] += s.yy;
}

// Ghost j's columns from its source's, the shear mirrored on a mirror wall.
void copy_source_columns(MomentumColumns& c, std::size_t j, std::size_t source,
                         double shear_sign) {
  c.density[j] = c.density[source];
  c.volume[j] = c.volume[source];
  c.sxx[j] = c.sxx[source];
  c.sxy[j] = shear_sign * c.sxy[source];
  c.syx[j] = shear_sign * c.syx[source];
  c.syy[j] = c.syy[source];
  c.tensile[j] = c.tensile[source];
}

}  // namespace

// The base's and the ghosts' columns in two orphaned loops (two barriers, each ~15 us on 2 cores
// with passive waiting), a base particle's damping stress in its own columns.
void pack_momentum_columns(const Particles& p, MomentumColumns& c, std::size_t from,
                           const std::vector<Stress>* base_damping) {
  const auto first = static_cast<long>(from), real = static_cast<long>(p.real);
#pragma omp for schedule(static)
  for (long q = first; q < real; ++q) {
    const auto b = static_cast<std::size_t>(q);
    pack_own_state(p, c, b);
    if (base_damping && b >= p.soil) add_base_damping(p, c, *base_damping, b);
  }
  const double shear_sign = p.mirror_ghosts ? -1.0 : 1.0;
  const auto ghosts = static_cast<long>(p.ghost_source.size());
#pragma omp for schedule(static)
  for (long g = 0; g < ghosts; ++g) {
    const std::size_t j = p.real + static_cast<std::size_t>(g);
    if (p.free_field_ghosts) {  // the free field's state, not the source's (free_field.h)
      pack_own_state(p, c, j);
      continue;
    }
    copy_source_columns(c, j, p.ghost_source[static_cast<std::size_t>(g)], shear_sign);
  }
}

void accumulate_momentum_sums(const Particles& p, const NeighbourList& list, const PairCache& cache,
                              const MomentumColumns& columns, const MomentumParameters& m,
                              PairScratch& scratch) {
  if (!m.artificial_stress)
    momentum_half_pairs<false, false>(p, list, cache, columns, m, scratch);
  else if (m.artificial_exponent == 4.0)
    momentum_half_pairs<true, true>(p, list, cache, columns, m, scratch);
  else
    momentum_half_pairs<true, false>(p, list, cache, columns, m, scratch);
}

}  // namespace slopesph
