// A free-field soil column: the level ground beside a slope as a 1D shear beam, the standard
// companion of the lateral boundaries of dynamic geotechnical FDM/FEM models (energy-and-
// boundaries.md section 4; Kramer 1996 ch. 7 for the shear beam). Vertically propagating SH waves
// in the base frame:
//   rho(y) dv/dt = d tau / dy - rho a_g(t)  (+ Rayleigh damping, seed eqs. 8-11),
//   d tau / dt  = G(y) dv/dy, capped by Mohr-Coulomb (below),
// v the horizontal velocity relative to the rigid base, tau = sigma_xy the dynamic shear stress on
// horizontal planes. Gravity is static in it: the column carries the shaking's shear only; its
// static stress is given (the SPH model's side column at the start of shaking, free_field.h).
// Staggered central differences, integrated by the same leapfrog as the SPH model (kick, drift,
// stresses, accelerations): nodes y_j = bottom + j dz, j = 0..N, with v = 0 at node 0 (the rigid
// base; on a compliant base, below) and the free surface at node N (half a cell of mass, tau = 0
// above it); stresses at the cell centres. Node spacing dz <= dp, as close to dp as the height
// allows: the CFL limit dz / Vs is then far above the model's step, and the damped limit of
// stiffness-proportional Rayleigh damping takes the column's highest frequency 2 Vs / dz too
// (highest_frequency(), SimulationImpl::stable_step).
// Strength: per cell |tau_static + tau| <= tau_f, tau_f = sqrt(R_f^2 - ((s_xx - s_yy) / 2)^2),
// R_f = c cos(phi) - (s_xx + s_yy) / 2 sin(phi) (seed eq. 17 on the in-plane Mohr circle, tension
// positive), with the static normal stresses, peak strength until the cell first reaches it and
// the residual strength after (the seed's drop; softening over a plastic strain is not followed).
// On a compliant base (compliant_base.h) node 0 is massless and held by the Lysmer & Kuhlemeyer
// (1969) dashpot Z = rho_b c_s of the half-space, in the frame of the outcrop motion as the SPH
// model's base columns: tau_0 - Z v_0 = 0, so v_0(t + dt/2) = tau_0(t) / Z at the kick, from the
// stress of the last evaluation. The free field is then the layer on that half-space, as the
// ground beside the model is.
#pragma once

#include <vector>

#include "solver/scenario.h"
#include "solver/summary.h"

namespace slopesph {

// What a cell of the column is made of and how strong it is under its static stress.
struct ColumnCell {
  double density = 0.0;         // kg/m^3
  double shear_modulus = 0.0;   // G, Pa
  double static_shear = 0.0;    // tau_static, Pa
  double peak_limit = 0.0;      // tau_f at peak strength, Pa
  double residual_limit = 0.0;  // tau_f at residual strength, Pa
};

// The shear a Mohr circle of static normal stresses sxx, syy (Pa, tension positive) can add
// before Mohr-Coulomb yield with cohesion c (Pa) and friction angle phi (rad): tau_f above.
double mohr_coulomb_shear_limit(double sxx, double syy, double cohesion, double friction);

class FreeFieldColumn {
 public:
  FreeFieldColumn() = default;
  // `cells` from bottom to top, one per dz = (top - bottom) / cells.size(); `base_impedance`
  // rho_b c_s of a compliant base's half-space (Pa s/m), 0 for the rigid base.
  FreeFieldColumn(double bottom, double top, std::vector<ColumnCell> cells,
                  double base_impedance = 0.0);

  void kick(double dt);   // v += a dt
  void drift(double dt);  // u += v dt, tau += G dv/dy dt (capped)
  // a = (d tau / dy) / rho + body_x (m/s^2, the base frame's -a_g), plus Rayleigh damping when
  // `rayleigh` (seed eq. 11 as solver/damping.h: -alpha v + beta (a_int - a_int_before) / dt).
  void accelerate(double body_x, const RayleighDamping& damping, bool rayleigh, double dt);

  // At height y (m), linear between nodes (velocity, displacement) or cell centres (shear, which
  // falls to 0 at the free surface); held at the ends.
  double velocity_at(double y) const;       // m/s
  double displacement_at(double y) const;   // m
  double dynamic_shear_at(double y) const;  // tau (the static part excluded), Pa
  double largest_displacement() const;      // max |u|, m
  // The extent of the cells that have reached their peak strength (m, from the lowest one's
  // bottom to the highest one's top), leaving out cells built at or past it (static shear at
  // least the peak limit: they yield at rest); empty while every other cell is elastic.
  HeightRange yielded_range() const;
  double node_displacement(std::size_t j) const { return u_[j]; }  // m, node j = 0..N

  double bottom() const { return bottom_; }
  double top() const { return top_; }
  bool empty() const { return cells_.empty(); }
  // 2 Vs_max / dz (rad/s): the highest frequency of the column's own lattice.
  double highest_frequency() const;

  // The evolving state as plain doubles (snapshots), and the way back; the cells are rebuilt by
  // whoever built the column.
  std::vector<double> state() const;
  void restore(const std::vector<double>& state);

 private:
  double interpolate_nodes(const std::vector<double>& values, double y) const;

  double bottom_ = 0.0, top_ = 0.0, dz_ = 0.0;
  double base_impedance_ = 0.0;  // Pa s/m; 0: node 0 is the rigid base
  std::vector<ColumnCell> cells_;
  // Nodes 0..N: displacement, velocity, acceleration, stress part of the acceleration.
  std::vector<double> u_, v_, a_, internal_;
  std::vector<double> tau_;      // per cell, dynamic, Pa
  std::vector<double> yielded_;  // per cell, 1 once it reached its peak strength
};

}  // namespace slopesph
