// Helpers for the solver's explicit eight-lane loops (the regular groups of half_pairs.h):
// unaligned loads, deinterleaving, lane-wise sqrt, and max/min that read the same for a double
// and for Lanes. Included by solver sources only: they are all built with the same -march, so
// these inline functions that pass vectors by value have one ABI.
#pragma once

#include <cmath>
#include <cstring>
#include <type_traits>

#ifdef __AVX512F__
#include <immintrin.h>
#endif

#include "solver/half_pairs.h"

namespace slopesph {

inline Lanes load(const double* from) {
  Lanes v;
  std::memcpy(&v, from, sizeof v);
  return v;
}

// A double, or eight consecutive ones (the twin of load).
template <typename T>
void store(double* to, const T& value) {
  std::memcpy(to, &value, sizeof value);
}

// x and y of eight consecutive Vec2 (x, y interleaved).
inline void load_pairs(const double* from, Lanes& x, Lanes& y) {
  const Lanes low = load(from), high = load(from + kGroup);
  x = __builtin_shuffle(low, high, LaneIndex{0, 2, 4, 6, 8, 10, 12, 14});
  y = __builtin_shuffle(low, high, LaneIndex{1, 3, 5, 7, 9, 11, 13, 15});
}

template <typename T>
T splat(double value) {
  if constexpr (std::is_same_v<T, double>) {
    return value;
  } else {
    return T{} + value;
  }
}

// std::max and std::min, lane by lane for Lanes (the same selects as std::max's a < b ? b : a).
template <typename T>
T larger(T a, T b) {
  return a < b ? b : a;
}
template <typename T>
T smaller(T a, T b) {
  return b < a ? b : a;
}

// mask ? a : b, lane by lane for Lanes and their comparison masks.
template <typename Mask, typename T>
T choose(Mask mask, T a, T b) {
  return mask ? a : b;
}

inline double root(double value) { return std::sqrt(value); }
inline Lanes root(Lanes value) {
#ifdef __AVX512F__
  // The masked form: the unmasked one trips GCC 12's -Wmaybe-uninitialized in its header.
  const __m512d all = reinterpret_cast<__m512d>(value);
  return reinterpret_cast<Lanes>(_mm512_mask_sqrt_pd(all, 0xFF, all));
#else
  for (int l = 0; l < static_cast<int>(kGroup); ++l) value[l] = std::sqrt(value[l]);
  return value;
#endif
}

}  // namespace slopesph
