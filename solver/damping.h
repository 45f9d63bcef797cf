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
// xi = beta w_max / 2, w_max in rad/s (max_lattice_frequency when it is not positive and finite):
// the limit of the two-frequency form below with w_damping = w_elastic = w_max.
double stable_time_step(const Scenario& scenario, double max_speed, bool rayleigh_active,
                        double w_max);
// The same where the damping operator is not the elastic one: K (the elastic operator, highest
// frequency w_elastic) and beta K_d (the damping stress's, K_d's highest eigenvalue w_damping^2;
// rayleigh_damping below). Symplectic Euler with a velocity term, v' = v - dt (K x + beta K_d v),
// x' = x + dt v', is stable when dt^2 K + 2 dt beta K_d < 4 (positive definite): for one mode
// that is the Jury condition 4 - w^2 dt^2 - 2 beta w^2 dt > 0, whose root is the formula above,
// and for two symmetric operators that need not commute it holds with their largest eigenvalues,
// dt^2 w_elastic^2 + 2 dt beta w_damping^2 <= 4 (docs/performance.md). The 0.8 margin on top.
double stable_time_step(const Scenario& scenario, double max_speed, bool rayleigh_active,
                        double w_elastic, double w_damping);

// The stiffness-proportional damping stress weights beta_i (internal/damping_terms.h) bound
// a particle's correction C to this largest eigenvalue, that of a flat free surface's (M_yy ~ 0.5).
constexpr double kDampingCorrectionBound = 2.0;

// The damping acceleration of seed eq. 19 during gravity loading, -(xi / dt) v (m/s^2), v the
// velocity relative to the base.
inline Vec2 loading_damping(double xi, double dt, const Vec2& v) { return -(xi / dt) * v; }

// The Rayleigh damping of seed eq. 11 (from eqs. 8-10) during shaking: the damping force c_R u_dot
// divided by rho and applied against the motion. The mass part, returned here (m/s^2), is
// -alpha_R v on the velocity relative to the base (validation.md section 4). The stiffness part
// -beta_R K v is read through seed eqs. 9-10 as the divergence of a damping stress,
// sigma_d = beta_i (d sigma / dt), each particle's constitutive stress rate of the step (Hooke's
// increment and the Mohr-Coulomb return, without the Jaumann rotation) times its weight beta_i
// (= beta_R with full support, internal/damping_terms.h): it rides in the momentum columns with
// the stress, T = (sigma + sigma_d) C, through the same energy-conjugate divergence (forces.h,
// stress_update.h). In the elastic range that is -beta_R K v with K the elastic operator where C
// is bounded, and its power -sum_i V_i sigma_d,i : L_i = -sum_i V_i beta_i L_i : D : L_i <= 0
// (dissipative to round-off), which is how the budget takes its work. Sign convention: tension
// positive.
inline Vec2 rayleigh_mass_damping(const RayleighDamping& d, const Vec2& v) { return -d.alpha * v; }

// The same with w_max = max_lattice_frequency(scenario).
double stable_time_step(const Scenario& scenario, double max_speed, bool rayleigh_active);

}  // namespace slopesph
