// Internal state and stages of a Simulation (see simulation.h). Exposed for tests and the
// benchmark, which drive single steps.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "solver/boundaries.h"
#include "solver/compliant_base.h"
#include "solver/domain.h"
#include "solver/domain_guard.h"
#include "solver/elasticity.h"
#include "solver/energy_account.h"
#include "solver/forces.h"
#include "solver/free_field.h"
#include "solver/kernel.h"
#include "solver/load_balance.h"
#include "solver/materials.h"
#include "solver/neighbour_search.h"
#include "solver/particles.h"
#include "solver/simulation.h"
#include "solver/snapshot.h"
#include "solver/trust.h"

namespace slopesph {

// What drives one step: the body force, which damping is active and how the base carries stress.
struct Forcing {
  Vec2 body = Vec2::Zero();      // m/s^2 per unit mass in the base frame: (-a_g(t), -g(t))
  double loading_damping = 0.0;  // xi of seed eq. 19 (gravity stage), 0 when off
  bool rayleigh = false;         // seed eqs. 8-11 (shaking stage)
  // The base's stress: extrapolated from the soil (gravity loading, which builds the geostatic
  // state), or advanced from its own strain rate (shaking: no spurious work, boundaries.h).
  bool elastic_base = false;
  // s: an extrapolated base stress takes its overburden's share of `gravity_increment` (m/s^2,
  // this step's change of gravity) and relaxes toward the extrapolation over this time
  // (relax_base_stress, boundaries.h); 0: it is the extrapolation.
  double base_relaxation = 0.0;
  double gravity_increment = 0.0;
  // The base columns balanced by dashpots (shaking on a compliant base, compliant_base.h).
  bool compliant_base = false;
};

// The base's relaxation time in gravity loading (boundaries.h, relax_base_stress): long against
// the growing modes it cuts (0.02 s made them worse), short against the loading (5 s by default).
// Shaking's elastic base starts from the relaxed stress, with which the soil ended in equilibrium
// (taking the extrapolation itself there was a jump: on an undamped 60 degree slope it raised
// the kinetic energy to 11 times its value at the end of loading).
constexpr double kGravityBaseRelaxation = 0.2;

// Gravity loading's forcing for the step that ends at t + dt: ramped gravity (seed eq. 18), the
// loading damping (eq. 19), the relaxed base with this step's increment of gravity.
Forcing gravity_forcing(const GravityLoading& loading, double t, double dt);

struct FrameBuffers;  // simulation_run.cc

class SimulationImpl {
 public:
  SimulationImpl(const Scenario& scenario, const RunOptions& options);

  // One leapfrog step (seed eqs. 15-16): kick, drift, neighbours, stress, forces.
  void step(double dt, const Forcing& forcing);
  // Forces for the current state (used once before the first kick).
  void evaluate(double dt, const Forcing& forcing);

  Summary run(Observer& observer, const CancelToken& cancel);

  // Everything that determines the steps to come (solver/snapshot.h), and the way back: after
  // restore(), run() continues where the snapshot was taken, without on_start. Throws
  // std::invalid_argument for a snapshot whose particles are not this scenario's.
  RunSnapshot snapshot() const;
  void restore(const RunSnapshot& snapshot);
  const RunRecord& run_record() const { return run_; }

  double stable_step(bool rayleigh_active) const;
  // Measures the highest frequencies of the elastic operator and of the damping stress's
  // operator on the current particles (each warm started from its last measurement) for
  // stable_step(true); until the first call that uses max_lattice_frequency. Does nothing
  // without stiffness-proportional damping (beta = 0), whose step limit is the only one that
  // needs them.
  void measure_highest_frequency(int iterations);
  double highest_frequency() const { return highest_frequency_; }
  double damping_frequency() const { return damping_frequency_; }
  // The budget's stocks (kinetic, strain) now and its integrals since the last reset.
  Energies energies() const;
  // Work and dissipation integrals since the start of the run (gravity loading included): the
  // gravity-loading damping is works()[kDampingWork] before the reset.
  const Works& works() const { return works_; }
  void reset_after_gravity();

  Particles& particles() { return p_; }
  const Particles& particles() const { return p_; }
  const Scenario& scenario() const { return scenario_; }
  const NeighbourList& neighbours() const { return list_; }
  const FreeFieldSides& free_field() const { return free_field_; }
  // Free-field sides (discretization.side_boundary free_field): the switch from rollers that
  // begins the shaking (begin_shaking calls it; tests that drive steps call it themselves).
  void start_free_field();
  long steps() const { return steps_; }
  long csph_fallbacks() const { return csph_fallbacks_; }
  long neighbour_rebuilds() const { return rebuilds_; }
  double max_speed() const { return max_speed_; }

 private:
  // The stages of run(), each from where run_ stands: gravity loading (`starting`: from its
  // first force evaluation), the reset and records that begin the shaking, then shaking
  // (`starting`: from its first force evaluation and sample).
  void load_gravity(Observer& observer, const CancelToken& cancel, Progress& progress,
                    bool starting);
  void begin_shaking();
  void shake(Observer& observer, const CancelToken& cancel, Progress& progress, bool starting);
  // The monitor and energy sample and the frame due at shaking time `time`, if any.
  void observe_shaking(Observer& observer, double time, const std::vector<std::size_t>& monitors,
                       FrameBuffers& buffers);
  Summary finish_summary();
  // Between two steps: a snapshot for the observer when it asks for one (also when the run is
  // cancelled, so that it can be resumed), then the cancellation.
  void pause_point(Observer& observer, const CancelToken& cancel);
  // What kick_and_drift found: the largest soil speed (NaN when any is NaN), the largest squared
  // distance of a real particle from the last neighbour rebuild (infinite when there was none),
  // and the first soil particle outside the domain it was checked against.
  struct Advance {
    double max_speed = 0.0;
    double moved2 = 0.0;
    DomainExit outside;
    ModelDomain domain;
  };
  Advance kick_and_drift(double dt);
  // The base stress and the ghosts: the boundary stage of a force evaluation.
  void apply_boundaries(double dt, const Forcing& forcing);
  void refresh_neighbours(double moved2);
  // The ghosts after any change of their sources: mirrors, then the free field's (free_field.h).
  void refresh_ghosts();
  // The velocity gradient and the stress update; writes the soil's momentum columns.
  void update_stress(double dt);
  // The boundary stage, the rest of the momentum columns and the accelerations; the soil's
  // columns are update_stress's (or evaluate's) for the current stresses.
  void compute_forces(double dt, const Forcing& forcing);
  // Throws NumericalInstability naming `step` (1-based) and `time` when any soil particle is
  // faster than Vp or not finite.
  void check_stability(long step, double time) const;

  Scenario scenario_;
  ModelDomain domain_;
  int threads_;
  CubicSplineKernel kernel_;
  std::vector<SoilModel> soils_;  // scenario_.materials with their derived constants
  std::vector<Stress> base_target_;  // relax_base_stress's working memory
  std::vector<Stress> overburden_;   // of the base per unit gravity (boundaries.h)
  MomentumParameters momentum_;
  SideWalls walls_;
  double skin_;

  Particles p_;
  NeighbourList list_;
  PairCache cache_;
  PairScratchPtr scratch_;             // the pair loops' working memory
  MomentumColumns columns_;            // the stress stage's product for the momentum loop
  // The stiffness-proportional damping stress (damping.h): added to the momentum columns by the
  // stress update and the boundary stage while `damping_stress_` (a shaking step with Rayleigh
  // damping and beta > 0), its power kept in parts_ for the budget.
  bool damping_stress_ = false;
  std::vector<Stress> base_before_;   // the base's stress before the boundary stage
  std::vector<Stress> base_damping_;  // the base's damping stress, beta (sigma - before) / dt
  LoadBalance stress_balance_;         // the split of the per-particle stress update
  std::vector<Vec2> listed_position_;  // positions at the last neighbour rebuild
  std::vector<double> plastic_work_;   // J/m per particle, cumulative
  std::vector<double> pore_work_;      // J/m per particle, cumulative (a water table only)
  AccelerationParts parts_;
  std::vector<Works> work_chunks_;     // scratch of kick's deterministic sums
  Works works_{};                      // J/m, cumulative since the last reset
  double boundary_work_ = 0.0;         // J/m, work of the base's stress on the soil, cumulative
  FreeFieldSides free_field_;          // active while shaking with free-field sides
  CompliantBase compliant_;            // inactive on a rigid base
  BaseForces base_forces_;             // scratch of the compliant base's balance
  MomentumColumns stress_columns_;     // the stresses' alone, for a compliant base with damping
  const MomentumColumns& base_force_columns(bool damping_stress);
  double dashpot_work_ = 0.0;          // J/m, of a compliant base's dashpots, cumulative

  long steps_ = 0;
  long csph_fallbacks_ = 0;
  long rebuilds_ = 0;
  double max_speed_ = 0.0;
  bool accelerations_finite_ = true;  // at the last force evaluation
  double time_ = 0.0;                 // s since the start of the run
  double highest_frequency_ = 0.0;    // rad/s, 0 until measured
  std::vector<Vec2> frequency_mode_;  // the mode of the last measurement (warm start)
  double damping_frequency_ = 0.0;    // rad/s, of the damping operator (highest_frequency.h)
  std::vector<Vec2> damping_mode_;

  RunRecord run_;        // where run()'s stages stand
  bool resumed_ = false;  // restored from a snapshot: run() continues instead of starting
};

}  // namespace slopesph
