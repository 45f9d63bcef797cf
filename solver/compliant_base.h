// A compliant base for the shaking stage: the viscous boundary of Lysmer & Kuhlemeyer (1969) on an
// elastic half-space, with the ground motion entering as an upward incident wave
// (energy-and-boundaries.md section 4). Gravity loading stands on the rigid base; the dashpots
// and the static reactions of its end take over when the shaking begins.
//
// Frame. The solver's velocities are relative to a frame that moves with the outcrop motion
// u_g(t) (the surface motion of the bare half-space, twice the incident wave u_i), so the body
// force stays -a_g(t), as on the rigid base. The Lysmer tractions on the model with the incident
// wave, in absolute velocities v, are
//   t_x = rho_b c_s (2 v_i - v_x) = -rho_b c_s (v_x - v_g),   t_y = -rho_b c_p v_y:
// in this frame plain dashpots on the relative velocity. A rigid base is the limit of a stiff
// half-space (v_rel = 0 at the base), the energy taken from the incident wave is the body force's
// work (Energies::base_work) and the dashpots' work is what the model radiates back into the
// half-space (Energies::base_dashpot_work). Monitor accelerations, a_rel + a_g, are absolute in
// both. A within motion (incident plus the waves coming down) cannot be applied this way without
// deconvolving it through the model: the contract refuses it with a compliant base.
//
// Columns. Each lattice column of base particles (the boundary_layers rows, one spacing wide)
// moves as one massless strip: the model's pair forces on its particles (the momentum equation's
// terms, forces.h base_pair_forces) F_c, the static reaction R_c = -F_c(0) (the forces when
// shaking begins, from the geostatic state) and the dashpot are in balance,
//   F_c(t) + R_c - Z_c v_c = 0,   Z_c = dp (rho_b c_s, rho_b c_p)   (N s/m per m),
// with R_c's vertical parts summing to the soil's weight (hold_reactions),
// so each column takes v_c(t + dt/2) = (F_c(t) + R_c) / Z_c from the forces of the last
// evaluation, the leapfrog's kick. Explicit: a column relaxes against the soil at the rate
// k / Z ~ (rho_s Vs^2 / dp) / (rho_b c_b), so the soil's CFL step keeps it stable where the
// half-space is not softer than the soil (stable_under). F_c is the stresses' alone, without the
// stiffness damping stress the soil's momentum columns carry (simulation_step.cc:
// base_force_columns): beta D : L of the column's own velocity in F_c is a feedback whose gain
// beta k / Z no step lowers (the seed soil on its own half-space blew up in the first shaking
// step). The base particles move with their column (their stress follows their own strain rate, boundaries.h).
// On roller sides the columns under the side walls hold v_x = 0, as the soil there does.
#pragma once

#include <cstdint>
#include <vector>

#include "solver/energy_account.h"
#include "solver/forces.h"
#include "solver/particles.h"
#include "solver/scenario.h"

namespace slopesph {

// The half-space under `soil`: the base's constants, each one not given (NaN) taken from `soil`.
Material half_space(const BaseBoundary& base, const Material& soil);
// Whether the half-space's impedances rho c_s and rho c_p are at least those of `soil`. The
// columns' explicit balance is stable there (measured on a level layer: with a half-space twice
// as soft it holds at Courant number 0.2 but not 0.3, three times as soft not at all); a
// half-space softer than the soil on it is refused (api/).
bool stable_under(const BaseBoundary& base, const Material& soil);

// What a compliant base carries from one step to the next (a run's snapshot holds it): the
// columns' forces at the last evaluation and their static reactions, N/m.
struct CompliantBaseState {
  std::vector<Vec2> force, viscous_force, artificial_force;  // total, and its two numerical parts
  std::vector<Vec2> reaction;  // R_c (hold_reactions); empty until the shaking's first evaluation
};

class CompliantBase {
 public:
  CompliantBase() = default;  // a rigid base: nothing to do
  // Groups the base particles of `p` (as built, at rest) into columns with their impedances.
  CompliantBase(const Scenario& scenario, const Particles& p);

  bool active() const { return !impedance_.empty(); }
  // Whether the columns move: from the shaking's first evaluation on.
  bool moving() const { return !state_.reaction.empty(); }

  // Sums the base particles' forces (forces.h, index b - p.soil) into their columns'.
  void gather(const BaseForces& forces);
  // Holds the columns' current forces as the static reactions, R_c = -F_c: the columns start to
  // move. Their vertical sum is then set to `weight` (N/m, the soil's weight, which frictionless
  // side walls do not share) by the same share on every column: gravity loading ends close to
  // equilibrium, not at it, and a dashpot base has no stiffness, so a total that missed the weight
  // would sink or lift the whole model at a steady speed (measured: 1.3 mm/s on a 10 m layer).
  void hold_reactions(double weight);
  // The kick of the columns: each column's particles take v_c(t + dt/2) from the forces at t.
  // Adds to `works` the work of the pair forces' viscous and artificial parts on the base
  // particles over the kick (their share of those terms) and returns the work of the dashpots
  // and reactions on the model, -F_c . (v_old + v_new) / 2 dt summed (J/m, negative: radiated).
  double kick(Particles& p, double dt, Works& works) const;

  const CompliantBaseState& state() const { return state_; }
  CompliantBaseState& state() { return state_; }

  // Column of each base particle (index b - p.soil) and each column's impedance Z_c, N s/m per m.
  const std::vector<std::uint32_t>& column_of() const { return column_of_; }
  const std::vector<Vec2>& impedance() const { return impedance_; }

 private:
  std::vector<std::uint32_t> column_of_;
  std::vector<Vec2> impedance_;
  std::vector<std::uint8_t> held_x_;  // under a roller wall
  CompliantBaseState state_;
};

}  // namespace slopesph
