// The per-particle stress update of stress_update.h, written once for a double (one particle) and
// for Lanes (eight consecutive particles, one lane each). Sources: CSPH correction (seed eq. 5),
// continuity, Jaumann rate and Hooke's law in plane strain (kinematics.h), Mohr-Coulomb with the
// strength drop (seed eq. 17), artificial stress (Gray et al. 2001).
#include "solver/stress_update.h"

#include <cstring>
#include <type_traits>

#include "solver/csph.h"
#include "solver/kinematics.h"
#include "solver/stress_terms.h"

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

template <typename T>
StressT<T> gather_stress(const std::vector<Stress>& s, std::size_t i) {
  return {gather<T>(i, [&](std::size_t k) { return s[k].xx; }),
          gather<T>(i, [&](std::size_t k) { return s[k].yy; }),
          gather<T>(i, [&](std::size_t k) { return s[k].zz; }),
          gather<T>(i, [&](std::size_t k) { return s[k].xy; })};
}

template <typename T>
Stress lane_stress(const StressT<T>& s, std::size_t l) {
  return {lane(s.xx, l), lane(s.yy, l), lane(s.zz, l), lane(s.xy, l)};
}

template <typename T>
void scatter_stress(std::vector<Stress>& to, std::size_t i, const StressT<T>& s) {
  for (std::size_t l = 0; l < kWidth<T>; ++l) to[i + l] = lane_stress<T>(s, l);
}

template <typename T>
void store(double* to, const T& value) {
  std::memcpy(to, &value, sizeof value);
}

// What the momentum loop will read of these particles (accumulate_momentum_sums' packing, from
// values still in registers).
template <typename T>
void write_momentum_columns(const Particles& p, MomentumColumns& c, std::size_t i,
                            const StressT<T>& stress, const T& density) {
  const StressPerDensitySquared<T> s = stress_per_density_squared(stress, density);
  store(c.density.data() + i, density);
  store(c.sxx.data() + i, s.xx);
  store(c.sxy.data() + i, s.xy);
  store(c.syy.data() + i, s.yy);
  for (std::size_t l = 0; l < kWidth<T>; ++l)
    c.tensile[i + l] = is_tensile(p.artificial_stress[i + l]);
}

// The CSPH loop's sums (csph.cc): moment matrix M (xx, xy = yx, yy) and raw gradient.
template <typename T>
struct GradientSums {
  T mxx, mxy, myy, rxx, rxy, ryx, ryy;
};

template <typename T>
GradientSums<T> gradient_sums(const PairCache& c, std::size_t i) {
  PairSum total[kWidth<T>];
  for (std::size_t l = 0; l < kWidth<T>; ++l) c.sums.total(i + l, total[l]);
  auto slot = [&](int s) { return gather<T>(i, [&](std::size_t k) { return total[k - i].v[s]; }); };
  return {slot(0), slot(1), slot(2), slot(3), slot(4), slot(5), slot(6)};
}

// L = raw M^-1, the identity standing for M^-1 where M is near-singular or not finite (as
// csph_correction).
template <typename T>
struct Gradient {
  T xx, xy, yx, yy;
  MaskOf<T> fallback;
};

template <typename T>
Gradient<T> corrected_gradient_of(const GradientSums<T>& s) {
  const T det = s.mxx * s.myy - s.mxy * s.mxy;
  const MaskOf<T> usable = (det - det == 0.0) & (larger(det, -det) >= kCsphMinDeterminant);
  const T inverse_det = 1.0 / det;
  const T one = splat<T>(1.0), zero = splat<T>(0.0);
  const T i00 = choose(usable, s.myy * inverse_det, one);
  const T i01 = choose(usable, -s.mxy * inverse_det, zero);  // M^-1 is symmetric as M is
  const T i11 = choose(usable, s.mxx * inverse_det, one);
  return {s.rxx * i00 + s.rxy * i01, s.rxx * i01 + s.rxy * i11, s.ryx * i00 + s.ryy * i01,
          s.ryx * i01 + s.ryy * i11, usable == 0};
}

// Particles i .. i + width - 1; returns their CSPH fallbacks.
template <typename T>
long update_group(Particles& p, const PairCache& cache, const StressModel& m, double dt,
                  std::size_t i, std::vector<double>& plastic_work) {
  const Gradient<T> L = corrected_gradient_of(gradient_sums<T>(cache, i));
  // Continuity, d rho/dt = -rho div v, the factor bounded against a runaway compression step.
  const T density = gather<T>(i, [&](std::size_t k) { return p.density[k]; }) *
                    larger(splat<T>(0.5), 1.0 - (L.xx + L.yy) * dt);
  const StressT<T> s = gather_stress<T>(p.stress, i);
  const StressT<T> rotated = s + jaumann_rotation_of(s, spin_of(L.xy, L.yx), dt);
  const StressT<T> trial =
      rotated + hooke_increment_of<StressT<T>>(
                    m.elastic, strain_increment_of<StrainT<T>>(L.xx, L.xy, L.yx, L.yy, dt));

  // Inside its surface (peak until failed, residual after), a trial stress stands; any other
  // particle, a non-finite one included, takes the scalar return, which also sets `failed`.
  const MohrCircle<T> circle = mohr_circle<T>(trial);
  const MaskOf<T> failed =
      gather<T>(i, [&](std::size_t k) { return p.failed[k] ? 1.0 : 0.0; }) != 0.0;
  const MaskOf<T> inside =
      choose(failed, yield_value_of(circle, trial.zz, m.material.residual_surface()) <= 0.0,
             yield_value_of(circle, trial.zz, m.material.peak_surface()) <= 0.0);
  StressT<T> stress = trial;
  bool all_inside = true;
  long fallbacks = 0;
  for (std::size_t l = 0; l < kWidth<T>; ++l) {
    const std::size_t k = i + l;
    p.density[k] = lane(density, l);
    fallbacks += lane_true(L.fallback, l) ? 1 : 0;
    if (lane_true(inside, l)) continue;
    all_inside = false;
    const PlasticReturn r = m.material.return_map(lane_stress<T>(trial, l), p.failed[k]);
    set_lane(stress.xx, l, r.stress.xx);
    set_lane(stress.yy, l, r.stress.yy);
    set_lane(stress.zz, l, r.stress.zz);
    set_lane(stress.xy, l, r.stress.xy);
    p.plastic_strain[k] += r.plastic_shear;
    plastic_work[k] += r.plastic_work * p.mass[k] / lane(density, l);
  }
  scatter_stress<T>(p.stress, i, stress);
  const MohrCircle<T> final_circle = all_inside ? circle : mohr_circle<T>(stress);
  scatter_stress<T>(p.artificial_stress, i,
                    artificial_stress_of(stress, final_circle, density, m.artificial_coefficient));
  write_momentum_columns<T>(p, cache.momentum, i, stress, density);
  return fallbacks;
}

}  // namespace

StressUpdateCounts update_stresses(Particles& p, const PairCache& cache, const StressModel& model,
                                   double dt, std::size_t begin, std::size_t end,
                                   std::vector<double>& plastic_work) {
  StressUpdateCounts counts;
  std::size_t i = begin;
  for (; i + kStressGroup <= end; i += kStressGroup)
    counts.csph_fallbacks += update_group<Lanes>(p, cache, model, dt, i, plastic_work);
  for (; i < end; ++i)
    counts.csph_fallbacks += update_group<double>(p, cache, model, dt, i, plastic_work);
  return counts;
}

}  // namespace slopesph
