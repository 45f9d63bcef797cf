// Bishop's simplified method of slices (Bishop 1955, "The use of the slip circle in the stability
// analysis of slopes", Geotechnique 5(1); Duncan & Wright 2014, sec. 6.8): moment equilibrium of
// the whole mass about the circle's centre, vertical force equilibrium of each slice, side forces
// horizontal. No tension crack; strength c' + (sigma - u) tan(phi') in effective stress, u the pore
// pressure of a water table at the slice's base (zero in dry ground).
#pragma once

#include "stability/slice_terms.h"

namespace slopesph::stability {

// Whitman & Bailey (1967), followed by Duncan & Wright (2014, sec. 6.8): where m_alpha falls
// below about 0.2 on the toe side (alpha < 0), the slice's normal force, (W - c l sin(alpha)/F) /
// m_alpha, grows without bound and the factor of safety means nothing; such circles are rejected.
// On the crest side m_alpha >= cos(alpha) and the term tends to c l: nothing to guard.
constexpr double kMinimumMAlpha = 0.2;

// The factor of safety of the mass under gravity and a horizontal force kh W on each slice at its
// centre of mass, pointing the way the mass slides (the worse direction); infinity when the
// circle is rejected (the m_alpha guard, or no moment drives it):
//   F = sum[(c b + (W - u b) tan(phi)) / m_alpha] / sum[W a / R + kh W d / R],
//   m_alpha = cos(alpha) + sin(alpha) tan(phi) / F   (Duncan & Wright 2014, eqs. 6.73, 7.1),
// a the horizontal distance from the centre to the slice's middle (R sin(alpha) for a base on
// the circle; alpha is the base chord's inclination), d the height of the circle's centre above
// the slice's centre of mass, W its weight (saturated below the water table) and u the pore
// pressure at its base (Duncan & Wright 2014, eq. 6.74, effective stress). F appears on both
// sides:
// fixed-point iteration to |dF| <= 1e-9 F.
double bishop_factor_of_safety(const SlipMass& mass, const SlipCircle& circle,
                               const Strength& strength, double kh);

// The kh at which this circle's factor of safety is 1: with F = 1 the equation above is linear
// in kh, kh = (sum[(c b + (W - u b) tan(phi)) / m_alpha(1)] - sum[W a / R]) / sum[W d / R].
// Infinity when the circle is rejected or the horizontal force does not drive it (d <= 0);
// negative when the circle fails under gravity alone.
double bishop_yield_coefficient(const SlipMass& mass, const SlipCircle& circle,
                                const Strength& strength);

}  // namespace slopesph::stability
