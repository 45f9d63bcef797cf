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

#include "solver/internal/half_pairs.h"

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

// The 8 x 8 transpose: lane l of columns[k] is rows[l][k]. Three rounds of two-source shuffles
// (single doubles, pairs, halves).
inline void transpose8(const Lanes (&rows)[kGroup], Lanes (&columns)[kGroup]) {
  Lanes singles[kGroup], pairs[kGroup];
  for (std::size_t r = 0; r < kGroup; r += 2) {
    singles[r] = __builtin_shuffle(rows[r], rows[r + 1], LaneIndex{0, 8, 2, 10, 4, 12, 6, 14});
    singles[r + 1] = __builtin_shuffle(rows[r], rows[r + 1], LaneIndex{1, 9, 3, 11, 5, 13, 7, 15});
  }
  for (std::size_t r : {0, 1, 4, 5}) {
    pairs[r] = __builtin_shuffle(singles[r], singles[r + 2], LaneIndex{0, 1, 8, 9, 4, 5, 12, 13});
    pairs[r + 2] =
        __builtin_shuffle(singles[r], singles[r + 2], LaneIndex{2, 3, 10, 11, 6, 7, 14, 15});
  }
  // pairs[k] (k < 4) holds columns k and k + 4 of rows 0-3; pairs[k + 4] those of rows 4-7.
  for (std::size_t k = 0; k < 4; ++k) {
    columns[k] = __builtin_shuffle(pairs[k], pairs[k + 4], LaneIndex{0, 1, 2, 3, 8, 9, 10, 11});
    columns[k + 4] = __builtin_shuffle(pairs[k], pairs[k + 4], LaneIndex{4, 5, 6, 7, 12, 13, 14, 15});
  }
}

}  // namespace slopesph
