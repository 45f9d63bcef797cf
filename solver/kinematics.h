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

// L_ab = dv_a / dx_b over a step dt: d = (L + L^T)/2 dt.
inline StrainIncrement strain_increment(const Eigen::Matrix2d& L, double dt) {
  return {L(0, 0) * dt, L(1, 1) * dt, 0.5 * (L(0, 1) + L(1, 0)) * dt};
}

// Spin w = (L_xy - L_yx) / 2, 1/s: the rotation rate of the material.
inline double spin(const Eigen::Matrix2d& L) { return 0.5 * (L(0, 1) - L(1, 0)); }

// Jaumann rate: sigma_dot = C:d + W sigma - sigma W. This returns the (W sigma - sigma W) dt part.
inline Stress jaumann_rotation(const Stress& s, double w, double dt) {
  const double r = w * dt;
  return {2.0 * r * s.xy, -2.0 * r * s.xy, 0.0, r * (s.yy - s.xx)};
}

// Hooke's law: d sigma = lambda tr(d eps) I + 2 G d eps, with d eps_zz = 0 (plane strain).
inline Stress hooke_increment(const ElasticConstants& e, const StrainIncrement& d) {
  const double volumetric = e.lambda * (d.xx + d.yy);
  return {volumetric + 2.0 * e.shear * d.xx, volumetric + 2.0 * e.shear * d.yy, volumetric,
          2.0 * e.shear * d.xy};
}

// Elastic strain energy density sigma : C^-1 : sigma / 2, J/m^3.
inline double strain_energy_density(const ElasticConstants& e, const Stress& s) {
  const double trace = s.xx + s.yy + s.zz;
  const double squares = s.xx * s.xx + s.yy * s.yy + s.zz * s.zz + 2.0 * s.xy * s.xy;
  const double nu_term = e.lambda / (3.0 * e.lambda + 2.0 * e.shear);
  return (squares - nu_term * trace * trace) / (4.0 * e.shear);
}

}  // namespace slopesph
