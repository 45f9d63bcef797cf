// Free-field side boundaries (discretization.side_boundary "free_field"): the ground beside the
// slope responds as a level site instead of moving with the base (energy-and-boundaries.md
// section 4; the free-field boundaries of dynamic FDM/FEM codes). How it maps onto SPH:
//  - Gravity loading is as with rollers (boundaries.h): the side columns hold v_x = 0 and the
//    ghosts mirror the soil, so the static state is the roller model's. When shaking begins, each
//    side whose outer lattice column holds soil gets a free-field column (free_field_column.h) from
//    the rigid base's first row (half a spacing below the soil, where the SPH base pins the motion:
//    the lattice layer behaves that much taller, docs/validation.md; on a compliant base a spacing
//    below the soil, on the half-space's dashpot, free_field_column.h) to the top of that column,
//    with the soil constants of the materials at its heights (materials.h), integrated in step with
//    the SPH model under the same base motion (body force -a_g in the base frame) and the same
//    Rayleigh damping. Its static stress is the profile of the mirror ghosts' stress at the end of
//    gravity loading (by height), so that switching sides exerts no force.
//  - The side columns are released from their rollers. The ghosts beyond a free-field wall carry
//    the free field at their height instead of the mirrored soil: velocity (v_ff(y), 0), stress
//    the static profile plus the column's dynamic shear tau_ff(y) as sigma_xy, and a position
//    mirrored across the wall displaced with the free field, x_g = 2 (x_w + u_ff(y)) - x_s, so a
//    side particle moving with the free field keeps its ghost at a lattice step. The pair sums
//    then apply the free field's stress as the traction on the side and its motion in the side
//    particles' velocity gradient. Ghosts of base particles stay mirrors, at rest on the rigid
//    base; on a compliant one they move with the column's base node (position and velocity as
//    above, the base's mirrored stress), as the ground beside the model's base does.
//  - Each soil particle of the outer lattice column is tied to the free field by viscous dashpots
//    (Lysmer & Kuhlemeyer 1969) over its dp of wall: force per metre -rho c_p dp (v_x - v_ff) and
//    -rho c_s dp v_y, i.e. accelerations -(c_p / dp)(v_x - v_ff) and -(c_s / dp) v_y, with the
//    particle's own soil's wave speeds. They absorb what the slope radiates toward the sides.
//  - The energy budget (observer.h Energies) books the dashpots' work (side_dashpot_work) and the
//    work the ghosts' stress and motion do on the soil and the base (side_stress_work; on a
//    compliant base the base's columns move, and their ghost pairs count as the soil's do):
//    with the energy-conjugate pair force (forces.h), the pairs of real particle i and ghost g
//    change K + U of the model by m_i m_g [v_i . S_g g_ig + v_g . S_i g_ig] per unit time
//    (S = sigma C / rho, g_ig = grad_i W; the first term is the ghost's share of the kick, the
//    second the ghost's share of the strain power V_i sigma_i : L_i). Each part is booked where
//    the step computes it: the kick with the kick's mean velocity, the strain power with the
//    stress at mid-step, so the account closes as the rest of the budget does.
#pragma once

#include <cstdint>
#include <vector>

#include "solver/domain.h"
#include "solver/free_field_column.h"
#include "solver/kernel.h"
#include "solver/neighbour_search.h"
#include "solver/particles.h"

namespace slopesph {

struct FreeFieldSide {
  double wall = 0.0;  // m, x of the wall
  FreeFieldColumn column;
  std::vector<double> profile_y;  // m, heights of the static profile, ascending
  std::vector<Stress> profile;    // Pa, the mirror ghosts' stress there at the start of shaking
  std::vector<std::uint32_t> dashpots;      // soil particles of the outer lattice column
  std::vector<double> listed_displacement;  // m, the column's u at the last neighbour rebuild

  bool active() const { return !column.empty(); }
  Stress static_stress_at(double y) const;
};

class FreeFieldSides {
 public:
  FreeFieldSides() = default;  // inactive: roller or periodic sides

  // Builds the columns from the particles at the end of gravity loading and releases the side
  // columns of the sides that have one from their rollers (Particles::side_fixed).
  void start(const Scenario& scenario, const ModelDomain& domain, Particles& p);
  bool active() const { return active_; }
  // Roller sides: the same columns beside the model, watched, not coupled. They take the base
  // motion and say where level ground of the side's soil would fail (FreeFieldColumn::
  // yielded_range, the summary's free_field_failure); the walls stay rollers, and nothing of the
  // columns reaches the model, its step included: advance_watched sub-steps them at their own
  // stable step.
  void watch(const Scenario& scenario, const ModelDomain& domain, const Particles& p);
  bool watching() const { return watching_; }
  // Advances the watched columns over dt (kick, drift, accelerate per sub-step).
  void advance_watched(const Scenario& scenario, double dt, double body_x, bool rayleigh);
  // 0 left, 1 right (an inactive side's column is empty).
  const FreeFieldSide& side(int s) const { return sides_[s]; }

  // The columns' leapfrog, in step with the model's (simulation_step.cc).
  void kick(double dt);
  void drift(double dt);
  void accelerate(double body_x, const RayleighDamping& damping, bool rayleigh, double dt);

  // Overwrites the soil-source ghosts of the free-field sides (after update_ghosts).
  void write_ghosts(Particles& p) const;
  // Adds the dashpot accelerations to the side columns' p.acceleration (after the momentum loop;
  // velocities at the same time level as the Rayleigh term's).
  void add_dashpots(Particles& p);
  // The ghosts' share of the soil's stress acceleration (the kick part of side_stress_work), and
  // of the base's on a compliant base.
  void measure_ghost_forces(const Particles& p, const NeighbourList& list,
                            const CubicSplineKernel& kernel);
  // Before a kick: the work over it of the dashpots and of the ghosts' forces (J/m), with the
  // kick's mean velocity v + a dt / 2 (side columns are free: no roller alters the kick).
  void add_kick_work(const Particles& p, double dt, double& dashpot_work,
                     double& stress_work) const;
  // Around a compliant base's kick (compliant_base.h): the base receivers' velocities before
  // it, then the work over it of the ghosts' forces on them (J/m, the stress part). Why: the
  // base's pair forces, ghosts' included, are booked as the dashpots' work -F_c . v, so the
  // ghosts' share of them comes back here, as the soil's share of its kick does above.
  void keep_base_velocities(const Particles& p);
  void add_base_kick_work(const Particles& p, double dt, double& stress_work) const;
  // Around the stress stage: keep the receivers' stress before it, then the ghosts' share of
  // the strain power over the step with the stress at mid-step (J/m, the stress part).
  void keep_stress_before(const Particles& p);
  double strain_work(const Particles& p, const NeighbourList& list, const CubicSplineKernel& kernel,
                     double dt) const;

  // At a neighbour rebuild: which real particles have ghost partners, and the columns' u then.
  void on_rebuild(const Particles& p, const NeighbourList& list);
  // An upper bound of how far a ghost has moved since the last rebuild beyond its source's
  // motion: twice the columns' largest change of u (m).
  double ghost_drift() const;
  // The domain whose walls are widened by each side's largest free-field displacement (the
  // guard of domain_guard.h follows the ground beside the slope).
  ModelDomain moving_domain(const ModelDomain& domain) const;
  // The largest frequency of the columns' own lattices (rad/s), for the damped step limit.
  double highest_frequency() const;

  // Everything that determines the future steps, as plain doubles (snapshots), and back.
  std::vector<double> state() const;
  // `p` and `list`: the restored particles and neighbour list.
  void restore(const Scenario& scenario, const ModelDomain& domain, const Particles& p,
               const NeighbourList& list, const std::vector<double>& s);

 private:
  // Each side's outer soil column, its static profile and its free-field column (start, watch).
  void build_sides(const Scenario& scenario, const ModelDomain& domain, const Particles& p);
  void build_column(const Scenario& scenario, const ModelDomain& domain, FreeFieldSide& side,
                    double top);
  void set_dashpot_rates(const Scenario& scenario, const Particles& p, double spacing);
  void find_receivers(const Particles& p, const NeighbourList& list);

  bool active_ = false;
  bool watching_ = false;                   // roller sides with watched columns (watch)
  bool compliant_base_ = false;             // the base moves: its receivers' ghost work counts
  FreeFieldSide sides_[2];                  // left, right
  std::vector<std::uint32_t> receivers_;    // real particles with ghost partners (last rebuild)
  std::vector<Vec2> ghost_acceleration_;    // per soil receiver, m/s^2 (kick part)
  std::vector<Vec2> dashpot_acceleration_;  // per dashpot particle of both sides, m/s^2
  std::vector<Vec2> dashpot_rate_;          // (c_p / dp, c_s / dp) per dashpot particle, 1/s
  std::vector<Stress> stress_before_;       // per receiver, Pa
  std::vector<Vec2> base_before_;           // per receiver, m/s (base ones; before their kick)
};

}  // namespace slopesph
