// Rayleigh damping coefficients (seed eq. 8; validation.md section 4) and the explicit time step
// they allow (sph-solids.md: stiffness-proportional damping limits the step).
#pragma once

#include "solver/scenario.h"

namespace slopesph {

// Same damping ratio `ratio` at f1 and f2 (Hz): alpha = 2 xi w1 w2 / (w1 + w2), beta = 2 xi / (w1 +
// w2).
RayleighDamping rayleigh_from_ratio(double ratio, double f1_hz, double f2_hz);

// xi(w) = alpha / (2 w) + beta w / 2.
double rayleigh_ratio(const RayleighDamping& damping, double omega);

// Highest circular frequency a lattice of spacing dp carries, w_max ~ 2 Vp / dp with the fastest
// soil's Vp (sph-solids.md):
// the cost estimate's value, without particles. A run measures its own operator's
// (highest_frequency.h): about 0.56-0.75 of this on the seed slope at rest, and up to 1.8 times
// it on the failing seed slope at 0.5 and 1 m (the energy-conjugate operator in deformed
// neighbourhoods; estimate.cc).
double max_lattice_frequency(const Scenario& scenario);

// Stable explicit step: the CFL limit cfl h / (Vp + |v|max) and, when stiffness-proportional
// damping is active, the damped central-difference limit 0.8 (2 / w_max)(sqrt(1 + xi^2) - xi),
// xi = beta w_max / 2, w_max in rad/s (max_lattice_frequency when it is not positive and finite).
double stable_time_step(const Scenario& scenario, double max_speed, bool rayleigh_active,
                        double w_max);
// The damping acceleration of seed eq. 19 during gravity loading, -(xi / dt) v (m/s^2), v the
// velocity relative to the base.
inline Vec2 loading_damping(double xi, double dt, const Vec2& v) { return -(xi / dt) * v; }

// The Rayleigh damping acceleration of seed eq. 11 (from eqs. 8-10) during shaking (m/s^2), the
// damping force c_R u_dot divided by rho and applied against the motion: the mass part
// -alpha_R v on the velocity relative to the base (validation.md section 4), and the stiffness
// part -beta_R K v read through seed eqs. 9-10 as beta_R times the rate of the internal force over
// the last step, (a_int(t) - a_int(t - dt)) / dt, a_int = div(sigma) / rho; with a_int = -K u that
// is -beta_R K v. Sign convention: tension positive, a_int the stress part of the momentum
// equation (forces.h).
inline Vec2 rayleigh_damping(const RayleighDamping& d, double dt, const Vec2& v,
                             const Vec2& internal, const Vec2& previous_internal) {
  return -d.alpha * v + (d.beta / dt) * (internal - previous_internal);
}

// The same with w_max = max_lattice_frequency(scenario).
double stable_time_step(const Scenario& scenario, double max_speed, bool rayleigh_active);

}  // namespace slopesph
