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

// Highest circular frequency the lattice carries, w_max ~ 2 Vp / dp (sph-solids.md).
double max_lattice_frequency(const Scenario& scenario);

// Stable explicit step: the CFL limit cfl h / (Vp + |v|max) and, when stiffness-proportional
// damping is active, the damped central-difference limit (2 / w_max)(sqrt(1 + xi^2) - xi).
double stable_time_step(const Scenario& scenario, double max_speed, bool rayleigh_active);

}  // namespace slopesph
