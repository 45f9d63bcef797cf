// The CSPH correction M^-1 (seed eq. 5) for one particle (double) or eight (Lanes), one formula
// for csph_correction and the eight-particle stress update. Solver sources only (lanes.h).
#pragma once

#include "solver/csph.h"
#include "solver/internal/lanes.h"

namespace slopesph {

// M^-1 of the symmetric moment matrix M (xx, xy = yx, yy), or the identity where M is
// near-singular or not finite (`fallback`: a bool, or a mask per lane).
template <typename T>
struct CsphInverse {
  T xx, xy, yy;
  decltype(T{} < T{}) fallback;
};

template <typename T>
CsphInverse<T> csph_inverse(T mxx, T mxy, T myy) {
  const T det = mxx * myy - mxy * mxy;
  const auto usable = (det - det == 0.0) & (larger(det, -det) >= kCsphMinDeterminant);
  const T inverse_det = 1.0 / det;
  const T one = splat<T>(1.0), zero = splat<T>(0.0);
  return {choose(usable, myy * inverse_det, one), choose(usable, -mxy * inverse_det, zero),
          choose(usable, mxx * inverse_det, one), usable == 0};
}

}  // namespace slopesph
