// The per-particle stress update of stress_update.h, written once for a double (one particle) and
// for Lanes (eight consecutive particles, one lane each). Sources: CSPH correction (seed eq. 5),
// continuity, Jaumann rate and Hooke's law in plane strain (kinematics.h), Mohr-Coulomb with the
// strength drop (seed eq. 17), artificial stress (Gray et al. 2001).
#include "solver/stress_update.h"

#include <algorithm>
#include <cstring>
#include <type_traits>

#include "solver/internal/csph_terms.h"
#include "solver/internal/damping_terms.h"
#include "solver/internal/pair_scratch.h"
#include "solver/kinematics.h"
#include "solver/internal/stress_terms.h"

namespace slopesph {

namespace {

static_assert(kStressGroup == kGroup, "a group is one Lanes value per quantity");

template <typename T>
constexpr bool kScalar = std::is_same_v<T, double>;
template <typename T>
constexpr std::size_t kWidth = kScalar<T> ? 1 : kStressGroup;
template <typename T>
using StressT = std::conditional_t<kScalar<T>, Stress, StressOf<T>>;
template <typename T>
using StrainT = std::conditional_t<kScalar<T>, StrainIncrement, StrainIncrementOf<T>>;
template <typename T>
using MaskOf = decltype(T{} < T{});  // bool, or a vector of 64-bit lane masks

template <typename T>
double lane(const T& v, std::size_t l) {
  if constexpr (kScalar<T>) {
    return v;
  } else {
    return v[l];
  }
}
template <typename T>
void set_lane(T& v, std::size_t l, double value) {
  if constexpr (kScalar<T>) {
    v = value;
  } else {
    v[l] = value;
  }
}
template <typename Mask>
bool lane_true(const Mask& mask, std::size_t l) {
  if constexpr (std::is_same_v<Mask, bool>) {
    return mask;
  } else {
    return mask[l] != 0;
  }
}

// field(k) for the particles k = i .. i + width - 1, as one T.
template <typename T, typename Field>
T gather(std::size_t i, Field&& field) {
  T v{};
  for (std::size_t l = 0; l < kWidth<T>; ++l) set_lane(v, l, field(i + l));
  return v;
}

// Eight stresses (xx, yy, zz, xy each, 32 bytes) are four Lanes in memory; a 4 x 8 transpose of
// shuffles turns them into one Lanes per component, and back.
static_assert(sizeof(Stress) == 4 * sizeof(double), "Stress is four packed doubles");
const LaneIndex kLowHalves = {0, 1, 2, 3, 8, 9, 10, 11}, kHighHalves = {4, 5, 6, 7, 12, 13, 14, 15};
const LaneIndex kEvenPairs = {0, 4, 8, 12, 1, 5, 9, 13}, kOddPairs = {2, 6, 10, 14, 3, 7, 11, 15};

StressOf<Lanes> stresses_to_lanes(const Stress* s) {
  const Lanes l0 = load(&s[0].xx), l1 = load(&s[2].xx), l2 = load(&s[4].xx), l3 = load(&s[6].xx);
  // (xx, yy) and (zz, xy) of particles 0-3, then of 4-7.
  const Lanes xy_low = __builtin_shuffle(l0, l1, kEvenPairs);
  const Lanes zs_low = __builtin_shuffle(l0, l1, kOddPairs);
  const Lanes xy_high = __builtin_shuffle(l2, l3, kEvenPairs);
  const Lanes zs_high = __builtin_shuffle(l2, l3, kOddPairs);
  return {__builtin_shuffle(xy_low, xy_high, kLowHalves),
          __builtin_shuffle(xy_low, xy_high, kHighHalves),
          __builtin_shuffle(zs_low, zs_high, kLowHalves),
          __builtin_shuffle(zs_low, zs_high, kHighHalves)};
}

void lanes_to_stresses(const StressOf<Lanes>& v, Stress* s) {
  const Lanes xy_low = __builtin_shuffle(v.xx, v.yy, kLowHalves);
  const Lanes xy_high = __builtin_shuffle(v.xx, v.yy, kHighHalves);
  const Lanes zs_low = __builtin_shuffle(v.zz, v.xy, kLowHalves);
  const Lanes zs_high = __builtin_shuffle(v.zz, v.xy, kHighHalves);
  const Lanes out[4] = {__builtin_shuffle(xy_low, zs_low, kEvenPairs),
                        __builtin_shuffle(xy_low, zs_low, kOddPairs),
                        __builtin_shuffle(xy_high, zs_high, kEvenPairs),
                        __builtin_shuffle(xy_high, zs_high, kOddPairs)};
  std::memcpy(&s[0].xx, out, sizeof out);
}

template <typename T>
StressT<T> gather_stress(const std::vector<Stress>& s, std::size_t i) {
  if constexpr (kScalar<T>) {
    return s[i];
  } else {
    return stresses_to_lanes(s.data() + i);
  }
}

template <typename T>
Stress lane_stress(const StressT<T>& s, std::size_t l) {
  return {lane(s.xx, l), lane(s.yy, l), lane(s.zz, l), lane(s.xy, l)};
}

template <typename T>
void scatter_stress(std::vector<Stress>& to, std::size_t i, const StressT<T>& s) {
  if constexpr (kScalar<T>) {
    to[i] = s;
  } else {
    lanes_to_stresses(s, to.data() + i);
  }
}

template <typename T>
T load_column(const std::vector<double>& column, std::size_t i) {
  if constexpr (kScalar<T>) {
    return column[i];
  } else {
    return load(column.data() + i);
  }
}

// rho, V = m / rho and T = sigma C (forces.h) of these particles into the momentum columns.
template <typename T>
void store_corrected_columns(MomentumColumns& c, std::size_t i, const StressT<T>& stress,
                             const T& density, const T& mass, const CsphInverse<T>& correction) {
  const CorrectedStress<T> s =
      corrected_stress_of(stress, correction.xx, correction.xy, correction.yy);
  store(c.density.data() + i, density);
  store(c.volume.data() + i, mass / density);
  store(c.sxx.data() + i, s.xx);
  store(c.sxy.data() + i, s.xy);
  store(c.syx.data() + i, s.yx);
  store(c.syy.data() + i, s.yy);
}

// What the momentum loop will read of these particles (accumulate_momentum_sums' packing, from
// values still in registers): rho, V = m / rho, T = sigma C (forces.h), and whether R is not zero.
template <typename T>
void write_momentum_columns(MomentumColumns& c, std::size_t i, const StressT<T>& stress,
                            const StressT<T>& artificial, const T& density, const T& mass,
                            const CsphInverse<T>& correction) {
  store_corrected_columns(c, i, stress, density, mass, correction);
  const MaskOf<T> tensile = is_tensile(artificial) != 0;
  for (std::size_t l = 0; l < kWidth<T>; ++l) c.tensile[i + l] = lane_true(tensile, l) ? 1 : 0;
}

// The damping stress sigma_d = beta_i (sigma_new - sigma_rotated) / dt (damping.h) of these
// particles (zz included: it is part of the constitutive rate, though no in-plane power).
template <typename T>
StressT<T> damping_stress_of(double beta, const StressT<T>& rotated, const StressT<T>& stress,
                             const CsphInverse<T>& correction, double dt) {
  const T w = damping_weight<T>(beta, correction.xx, correction.xy, correction.yy) * (1.0 / dt);
  StressT<T> rate = stress;
  rate.xx = w * (stress.xx - rotated.xx);
  rate.yy = w * (stress.yy - rotated.yy);
  rate.zz = w * (stress.zz - rotated.zz);
  rate.xy = w * (stress.xy - rotated.xy);
  return rate;
}

// The CSPH loop's sums (csph.cc): moment matrix M (xx, xy = yx, yy) and raw gradient.
template <typename T>
struct GradientSums {
  T mxx, mxy, myy, rxx, rxy, ryx, ryy;
};

template <typename T>
GradientSums<T> gradient_sums(const PairScratch& c, std::size_t i) {
  if constexpr (kScalar<T>) {
    PairSum t;
    c.sums.total(i, t);
    return {t.v[0], t.v[1], t.v[2], t.v[3], t.v[4], t.v[5], t.v[6]};
  } else {
    Lanes rows[kGroup], columns[kGroup];
    for (std::size_t l = 0; l < kGroup; ++l) {
      PairSum t;
      c.sums.total(i + l, t);
      rows[l] = t.v;
    }
    transpose8(rows, columns);
    return {columns[0], columns[1], columns[2], columns[3], columns[4], columns[5], columns[6]};
  }
}

// L = raw M^-1, the identity standing for M^-1 where M is near-singular or not finite (as
// csph_correction), and M^-1 itself (the particle's correction times rho, particles.h).
template <typename T>
struct Gradient {
  T xx, xy, yx, yy;
  CsphInverse<T> inverse;
};

// The sums are volume weighted (csph.cc): M and the raw gradient of csph.h as they stand.
template <typename T>
Gradient<T> corrected_gradient_of(const GradientSums<T>& s) {
  const CsphInverse<T> m = csph_inverse(s.mxx, s.mxy, s.myy);
  return {s.rxx * m.xx + s.rxy * m.xy, s.rxx * m.xy + s.rxy * m.yy, s.ryx * m.xx + s.ryy * m.xy,
          s.ryx * m.xy + s.ryy * m.yy, m};
}

// C = M^-1 of each particle into p.correction.
template <typename T>
void store_corrections(Particles& p, std::size_t i, const CsphInverse<T>& c) {
  for (std::size_t l = 0; l < kWidth<T>; ++l)
    p.correction[i + l] = {lane(c.xx, l), lane(c.xy, l), lane(c.yy, l)};
}

template <typename T>
bool all_true(const MaskOf<T>& mask) {
  for (std::size_t l = 0; l < kWidth<T>; ++l)
    if (!lane_true(mask, l)) return false;
  return true;
}

// The particles' failure flags as a mask: eight bytes at once, and no lane loop when none has
// failed (most of a slope).
template <typename T>
MaskOf<T> failed_mask(const std::vector<std::uint8_t>& failed, std::size_t i) {
  if constexpr (kScalar<T>) {
    return failed[i] != 0;
  } else {
    std::uint64_t bytes;
    std::memcpy(&bytes, failed.data() + i, sizeof bytes);
    if (bytes == 0) return MaskOf<T>{};
    return gather<T>(i, [&](std::size_t k) { return failed[k] ? 1.0 : 0.0; }) != 0.0;
  }
}

// Particles i .. i + width - 1; returns their CSPH fallbacks.
template <typename T>
long update_group(Particles& p, const PairScratch& scratch, MomentumColumns& columns,
                  const SoilModel& soil, double artificial_coefficient, double dt,
                  std::size_t i, std::vector<double>& plastic_work,
                  std::vector<double>* pore_work, const DampingStress* damping) {
  const T old_density = load_column<T>(p.density, i);
  const Gradient<T> L = corrected_gradient_of(gradient_sums<T>(scratch, i));
  // C = M^-1: L_i = sum_j V_j (v_j - v_i) (x) C_i g_ij.
  const CsphInverse<T>& correction = L.inverse;
  store_corrections<T>(p, i, correction);
  // Continuity, d rho/dt = -rho div v, the factor bounded against a runaway compression step.
  const T density = old_density * larger(splat<T>(0.5), 1.0 - (L.xx + L.yy) * dt);
  store(p.density.data() + i, density);
  const StressT<T> s = gather_stress<T>(p.stress, i);
  const StressT<T> rotated = s + jaumann_rotation_of(s, spin_of(L.xy, L.yx), dt);
  const StressT<T> trial =
      rotated + hooke_increment_of<StressT<T>>(
                    soil.elastic, strain_increment_of<StrainT<T>>(L.xx, L.xy, L.yx, L.yy, dt));

  // Inside its surface (peak until failed, residual after), a trial stress stands; any other
  // particle, a non-finite one included, takes the scalar return, which also sets `failed`.
  const MohrCircle<T> circle = mohr_circle<T>(trial);
  const MaskOf<T> failed = failed_mask<T>(p.failed, i);
  MaskOf<T> inside =
      choose(failed, yield_value_of(circle, trial.zz, soil.strength.residual_surface()) <= 0.0,
             yield_value_of(circle, trial.zz, soil.strength.peak_surface()) <= 0.0);
  // Below the tension cut-off too; a particle part-way through its softening has a strength of
  // its own, which the scalar return computes.
  inside = inside & (larger(circle.centre + circle.radius, trial.zz) <= soil.strength.tensile_strength());
  if (soil.strength.softens())
    inside = inside & ((load_column<T>(p.plastic_history, i) == 0.0) | failed);
  StressT<T> stress = trial;
  const bool all_inside = all_true<T>(inside);
  for (std::size_t l = 0; l < kWidth<T> && !all_inside; ++l) {
    if (lane_true(inside, l)) continue;
    const std::size_t k = i + l;
    const PlasticReturn r =
        soil.strength.return_map(lane_stress<T>(trial, l), p.failed[k], p.plastic_history[k]);
    set_lane(stress.xx, l, r.stress.xx);
    set_lane(stress.yy, l, r.stress.yy);
    set_lane(stress.zz, l, r.stress.zz);
    set_lane(stress.xy, l, r.stress.xy);
    p.plastic_strain[k] += r.plastic_shear;
    plastic_work[k] += r.plastic_work * p.mass[k] / lane(density, l);
  }
  scatter_stress<T>(p.stress, i, stress);
  const MohrCircle<T> final_circle = all_inside ? circle : mohr_circle<T>(stress);
  const StressT<T> artificial =
      artificial_stress_of(stress, final_circle, density, artificial_coefficient);
  scatter_stress<T>(p.artificial_stress, i, artificial);
  // The momentum equation takes the total stress; the stress update acted on the effective one.
  const T pore_pressure = load_column<T>(p.pore_pressure, i);
  const T mass = load_column<T>(p.mass, i);
  StressT<T> carried = total_stress_of(stress, pore_pressure);
  if (damping) {
    const StressT<T> d = damping_stress_of<T>(damping->beta, rotated, stress, correction, dt);
    carried = carried + d;
    // V sigma_d : L, sigma_d symmetric (plane strain: no zz power).
    const T power = mass / density * (d.xx * L.xx + d.xy * (L.xy + L.yx) + d.yy * L.yy);
    store(damping->power.data() + i, power);
  }
  write_momentum_columns<T>(columns, i, carried, artificial, density, mass, correction);
  if (pore_work) {
    const T work = pore_pressure * (L.xx + L.yy) * dt / density;  // u div(v) dt / rho, J/kg
    for (std::size_t l = 0; l < kWidth<T>; ++l)
      (*pore_work)[i + l] += lane(work, l) * p.mass[i + l];
  }
  long fallbacks = 0;
  for (std::size_t l = 0; l < kWidth<T>; ++l) fallbacks += lane_true(L.inverse.fallback, l) ? 1 : 0;
  return fallbacks;
}

}  // namespace

long update_stresses(Particles& p, const PairScratch& scratch, MomentumColumns& columns,
                     const StressModel& model, double dt,
                     std::size_t begin, std::size_t end, std::vector<double>& plastic_work,
                     std::vector<double>* pore_work, const DampingStress* damping) {
  long fallbacks = 0;
  const double epsilon = model.artificial_coefficient;
  auto one_by_one = [&](std::size_t first, std::size_t last) {
    for (std::size_t k = first; k < last; ++k)
      fallbacks += update_group<double>(p, scratch, columns, model.soils[model.material[k]],
                                        epsilon, dt, k, plastic_work, pore_work, damping);
  };
  std::size_t i = begin;
  for (; i + kStressGroup <= end; i += kStressGroup) {
    const MaterialIndex first = model.material[i];
    const bool one_soil = std::all_of(model.material.begin() + static_cast<long>(i),
                                      model.material.begin() + static_cast<long>(i + kStressGroup),
                                      [first](MaterialIndex k) { return k == first; });
    if (one_soil)
      fallbacks += update_group<Lanes>(p, scratch, columns, model.soils[first], epsilon, dt, i,
                                       plastic_work, pore_work, damping);
    else
      one_by_one(i, i + kStressGroup);
  }
  one_by_one(i, end);
  return fallbacks;
}

}  // namespace slopesph
