// A running simulation's snapshot: everything that determines its future steps, as plain values,
// so that a run continued from it (Simulation's resuming constructor) takes bitwise the steps the
// uninterrupted run takes. What is left out is recomputed before every use (the pair cache, the
// pair loops' scratch and momentum columns) or changes no result (the load balance's split, which
// only moves whole groups between threads). visit_snapshot names every field once, for whoever
// stores a snapshot (server/results/checkpoint.cc).
#pragma once

#include <cstdint>
#include <type_traits>
#include <vector>

#include "solver/compliant_base.h"
#include "solver/energy_account.h"
#include "solver/neighbour_search.h"
#include "solver/observer.h"
#include "solver/particles.h"
#include "solver/summary.h"
#include "solver/trust.h"

namespace slopesph {

// The parts of each soil particle's acceleration at the last force evaluation that the budget
// needs besides the stress part (Particles::internal_acceleration), m/s^2.
struct AccelerationParts {
  std::vector<Vec2> artificial, viscous, damping;
  Vec2 body = Vec2::Zero();
  // The stiffness-proportional damping stress rides in the stress part (forces.h); its power at
  // the evaluation, V sigma_d : L per soil particle (empty when it is off) and the base's sum, W/m,
  // gives its work over the next kick (simulation_step.cc).
  std::vector<double> stiffness_power;
  double base_stiffness_power = 0.0;
};

// Where the stage loops of Simulation::run stand, and what the run has recorded for its summary.
struct RunRecord {
  Stage stage = Stage::gravity;  // gravity or shaking
  double stage_time = 0.0;       // s since the stage began
  double next_sample = 0.0;      // s of shaking: when the next monitor and energy sample is due
  double next_frame = 0.0;       // s of shaking: when the next frame is due
  // Set when shaking begins: the end of gravity loading, the soil's positions then, and the
  // energy balance's tracker.
  GravityEquilibrium equilibrium;
  std::vector<Vec2> shaking_start;  // m
  BalanceTracker::State balance;
};

// SimulationImpl's state between two steps (simulation_impl.h names each member's meaning).
struct SolverState {
  Particles particles;
  NeighbourList neighbours;
  std::vector<Vec2> listed_position;
  std::vector<double> plastic_work;
  std::vector<double> pore_work;  // J/m per soil particle
  AccelerationParts parts;
  Works works{};
  double boundary_work = 0.0;
  CompliantBaseState compliant_base;  // empty on a rigid base
  double dashpot_work = 0.0;
  long steps = 0, csph_fallbacks = 0, rebuilds = 0;
  double max_speed = 0.0;
  bool accelerations_finite = true;
  double time = 0.0;
  double highest_frequency = 0.0;
  std::vector<Vec2> frequency_mode;
  double damping_frequency = 0.0;  // of the damping stress's operator (highest_frequency.h)
  std::vector<Vec2> damping_mode;
  std::vector<double> free_field;  // FreeFieldSides::state()
};

struct RunSnapshot {
  RunRecord run;
  SolverState solver;
};

// How many doubles a value is made of, for the records of doubles a snapshot holds (0: not one).
template <typename T>
constexpr std::size_t doubles_in() {
  if constexpr (std::is_same_v<T, double>) return 1;
  if constexpr (std::is_same_v<T, Vec2>) return 2;
  if constexpr (std::is_same_v<T, Stress>) return 4;
  if constexpr (std::is_same_v<T, GradientCorrection>) return 3;
  if constexpr (std::is_same_v<T, Works>) return kWorkTerms;
  if constexpr (std::is_same_v<T, Energies>) return sizeof(Energies) / sizeof(double);
  return 0;
}
static_assert(sizeof(Vec2) == 2 * sizeof(double) && sizeof(Stress) == 4 * sizeof(double) &&
                  sizeof(GradientCorrection) == 3 * sizeof(double) &&
                  sizeof(Works) == kWorkTerms * sizeof(double),
              "a snapshot stores these records as packed doubles");

// Calls visit(name, field) for every field of `s` (a RunSnapshot, const or not), each name unique.
// Fields are doubles or records of them (doubles_in), vectors of those, integers, bools, the
// Stage, and vectors of unsigned integers. A member added to the snapshot's structs must be
// listed here, or a resumed run silently loses it (tests/unit/snapshot_test.cc notices).
template <typename Snapshot, typename Visit>
void visit_snapshot(Snapshot& s, Visit&& visit) {
  auto& r = s.run;
  visit("stage", r.stage);
  visit("stage_time", r.stage_time);
  visit("next_sample", r.next_sample);
  visit("next_frame", r.next_frame);
  visit("gravity_kinetic_energy", r.equilibrium.kinetic_energy);
  visit("gravity_kinetic_energy_ratio", r.equilibrium.kinetic_energy_ratio);
  visit("gravity_damping_dissipated", r.equilibrium.damping_dissipated);
  visit("gravity_max_velocity", r.equilibrium.max_velocity);
  visit("gravity_steps", r.equilibrium.steps);
  visit("gravity_yielded_particles", r.equilibrium.yielded_particles);
  visit("shaking_start", r.shaking_start);
  visit("balance_start", r.balance.start);
  visit("balance_largest_residual", r.balance.largest_residual);
  visit("balance_largest_scale", r.balance.largest_scale);

  auto& p = s.solver.particles;
  visit("soil", p.soil);
  visit("real", p.real);
  visit("position", p.position);
  visit("velocity", p.velocity);
  visit("acceleration", p.acceleration);
  visit("internal_acceleration", p.internal_acceleration);
  visit("displacement", p.displacement);
  visit("density", p.density);
  visit("mass", p.mass);
  visit("stress", p.stress);
  visit("pore_pressure", p.pore_pressure);
  visit("artificial_stress", p.artificial_stress);
  visit("correction", p.correction);
  visit("plastic_strain", p.plastic_strain);
  visit("plastic_history", p.plastic_history);
  visit("failed", p.failed);
  visit("side_fixed", p.side_fixed);
  visit("ghost_source", p.ghost_source);
  visit("ghost_offset", p.ghost_offset);
  visit("mirror_ghosts", p.mirror_ghosts);
  visit("free_field_ghosts", p.free_field_ghosts);

  auto& n = s.solver.neighbours;
  visit("neighbour_offsets", n.offsets);
  visit("neighbour_indices", n.indices);
  visit("neighbour_upper", n.upper);
  visit("neighbour_lower_from", n.lower_from);
  visit("neighbour_span_receivers", n.span_receivers);
  visit("neighbour_span", n.span);
  visit("neighbour_groups", n.groups);

  auto& v = s.solver;
  visit("listed_position", v.listed_position);
  visit("plastic_work", v.plastic_work);
  visit("pore_work", v.pore_work);
  visit("artificial_acceleration", v.parts.artificial);
  visit("viscous_acceleration", v.parts.viscous);
  visit("damping_acceleration", v.parts.damping);
  visit("body_acceleration", v.parts.body);
  visit("stiffness_damping_power", v.parts.stiffness_power);
  visit("base_stiffness_damping_power", v.parts.base_stiffness_power);
  visit("works", v.works);
  visit("boundary_work", v.boundary_work);
  visit("compliant_base_force", v.compliant_base.force);
  visit("compliant_base_viscous_force", v.compliant_base.viscous_force);
  visit("compliant_base_artificial_force", v.compliant_base.artificial_force);
  visit("compliant_base_reaction", v.compliant_base.reaction);
  visit("dashpot_work", v.dashpot_work);
  visit("steps", v.steps);
  visit("csph_fallbacks", v.csph_fallbacks);
  visit("neighbour_rebuilds", v.rebuilds);
  visit("max_speed", v.max_speed);
  visit("accelerations_finite", v.accelerations_finite);
  visit("time", v.time);
  visit("highest_frequency", v.highest_frequency);
  visit("frequency_mode", v.frequency_mode);
  visit("damping_frequency", v.damping_frequency);
  visit("damping_mode", v.damping_mode);
  visit("free_field", v.free_field);
}

}  // namespace slopesph
