// Principal-stress formulas shared by the scalar code and the eight-particle stress update
// (stress_update.cc): the in-plane Mohr circle, the Mohr-Coulomb yield value (seed eq. 17) and
// the artificial stress of Gray, Monaghan & Swift (2001). Templates over the number type T, a
// double or Lanes; S is a stress of that type (Stress, or StressOf<Lanes>). Solver sources only
// (lanes.h).
#pragma once

#include "solver/internal/lanes.h"
#include "solver/mohr_coulomb.h"
#include "solver/stress.h"

namespace slopesph {

// A stress (Pa) or strain increment (-) of eight particles, one lane each.
template <typename T>
struct StressOf {
  T xx, yy, zz, xy;
};
template <typename T>
struct StrainIncrementOf {
  T xx, yy, xy;
};

template <typename T>
StressOf<T> operator+(const StressOf<T>& a, const StressOf<T>& b) {
  return {a.xx + b.xx, a.yy + b.yy, a.zz + b.zz, a.xy + b.xy};
}

// Centre and radius of the in-plane Mohr circle: the principal stresses are centre +- radius.
template <typename T>
struct MohrCircle {
  T centre, half_diff, radius;
};

template <typename T, typename S>
MohrCircle<T> mohr_circle(const S& s) {
  const T centre = 0.5 * (s.xx + s.yy);
  const T half_diff = 0.5 * (s.xx - s.yy);
  // No overflow in Pa, and std::hypot is a libm call.
  return {centre, half_diff, root(half_diff * half_diff + s.xy * s.xy)};
}

// Seed eq. 17, tau_f = c + sigma tan(phi) (compression positive there), in principal stresses
// with tension positive: f = (s1 - s3) + (s1 + s3) sin(phi) - 2 c cos(phi) <= 0, from the largest
// and smallest principal
// stress, sigma_zz included, without sorting all three.
template <typename T>
T yield_value_of(const MohrCircle<T>& c, T zz, const YieldSurface& f) {
  const T s1 = larger(c.centre + c.radius, zz), s3 = smaller(c.centre - c.radius, zz);
  return (s1 - s3) + (s1 + s3) * f.sin_phi - f.two_c_cos_phi;
}

// R = -epsilon sigma_a / rho^2 for each tensile principal stress sigma_a, in the in-plane
// principal directions of s; zz is 0.
template <typename T, typename S>
S artificial_stress_of(const S& s, const MohrCircle<T>& c, T density, double coefficient) {
  const T zero = splat<T>(0.0);
  const T major = c.centre + c.radius, minor = c.centre - c.radius;
  const T scale = -coefficient / (density * density);
  const T r_major = choose(major > 0.0, scale * major, zero);
  const T r_minor = choose(minor > 0.0, scale * minor, zero);
  const T cos2 = choose(c.radius > 0.0, c.half_diff / c.radius, splat<T>(1.0));
  const T sin2 = choose(c.radius > 0.0, s.xy / c.radius, zero);
  const T r_centre = 0.5 * (r_major + r_minor), r_radius = 0.5 * (r_major - r_minor);
  return {r_centre + r_radius * cos2, r_centre - r_radius * cos2, zero, r_radius * sin2};
}

// T = sigma C (xx, xy, yx, yy; not symmetric), what the momentum loop reads of a particle
// (MomentumColumns): sigma where C = I. C is a particle's GradientCorrection (cxx, cxy = cyx,
// cyy).
template <typename T>
struct CorrectedStress {
  T xx, xy, yx, yy;
};
template <typename T, typename S>
CorrectedStress<T> corrected_stress_of(const S& s, T cxx, T cxy, T cyy) {
  return {s.xx * cxx + s.xy * cxy, s.xx * cxy + s.xy * cyy, s.xy * cxx + s.yy * cxy,
          s.xy * cxy + s.yy * cyy};
}

// The total stress sigma' - u I of an effective stress sigma' under pore pressure u
// (pore_pressure.h): what the momentum equation takes.
template <typename S, typename T>
S total_stress_of(S effective, T u) {
  effective.xx = effective.xx - u;
  effective.yy = effective.yy - u;
  effective.zz = effective.zz - u;
  return effective;
}

// Whether R is not zero (it is zero unless a principal stress is tensile): nonzero, or a mask
// per lane.
template <typename S>
auto is_tensile(const S& r) {
  return (r.xx != 0.0) | (r.xy != 0.0) | (r.yy != 0.0);
}

}  // namespace slopesph
