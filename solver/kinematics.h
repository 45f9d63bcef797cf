// Continuum kinematics for the stress update: strain rate and spin from the velocity gradient,
// the Jaumann (co-rotational) stress rate, and Hooke's law in plane strain (eps_zz = 0).
#pragma once

#include <Eigen/Core>

#include "solver/elasticity.h"
#include "solver/stress.h"

namespace slopesph {

// Symmetric strain increment (tensor components, not engineering shear); zz is zero in plane
// strain.
struct StrainIncrement {
  double xx = 0.0, yy = 0.0, xy = 0.0;
};

// The formulas are templates over the number type T (a double, or the eight lanes of the stress
// update's particle groups, stress_update.cc) with D a strain increment and S a stress of that
// type; the functions for a double below call them.

// L_ab = dv_a / dx_b over a step dt: d = (L + L^T)/2 dt.
template <typename D, typename T>
D strain_increment_of(T xx, T xy, T yx, T yy, double dt) {
  return {xx * dt, yy * dt, 0.5 * (xy + yx) * dt};
}
inline StrainIncrement strain_increment(const Eigen::Matrix2d& L, double dt) {
  return strain_increment_of<StrainIncrement>(L(0, 0), L(0, 1), L(1, 0), L(1, 1), dt);
}

// Spin w = (L_xy - L_yx) / 2, 1/s: the rotation rate of the material.
template <typename T>
T spin_of(T xy, T yx) {
  return 0.5 * (xy - yx);
}
inline double spin(const Eigen::Matrix2d& L) { return spin_of(L(0, 1), L(1, 0)); }

// Jaumann rate: sigma_dot = C:d + W sigma - sigma W. This returns the (W sigma - sigma W) dt part.
template <typename S, typename T>
S jaumann_rotation_of(const S& s, T w, double dt) {
  const T r = w * dt;
  return {2.0 * r * s.xy, -2.0 * r * s.xy, T{}, r * (s.yy - s.xx)};
}
inline Stress jaumann_rotation(const Stress& s, double w, double dt) {
  return jaumann_rotation_of(s, w, dt);
}

// Hooke's law: d sigma = lambda tr(d eps) I + 2 G d eps, with d eps_zz = 0 (plane strain).
template <typename S, typename D>
S hooke_increment_of(const ElasticConstants& e, const D& d) {
  const auto volumetric = e.lambda * (d.xx + d.yy);
  return {volumetric + 2.0 * e.shear * d.xx, volumetric + 2.0 * e.shear * d.yy, volumetric,
          2.0 * e.shear * d.xy};
}
inline Stress hooke_increment(const ElasticConstants& e, const StrainIncrement& d) {
  return hooke_increment_of<Stress>(e, d);
}

// Elastic strain energy density sigma : C^-1 : sigma / 2, J/m^3.
inline double strain_energy_density(const ElasticConstants& e, const Stress& s) {
  const double trace = s.xx + s.yy + s.zz;
  const double squares = s.xx * s.xx + s.yy * s.yy + s.zz * s.zz + 2.0 * s.xy * s.xy;
  const double nu_term = e.lambda / (3.0 * e.lambda + 2.0 * e.shear);
  return (squares - nu_term * trace * trace) / (4.0 * e.shear);
}

}  // namespace slopesph
