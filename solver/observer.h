// What a running simulation reports: stages, progress, particle frames, monitor and energy samples.
// The solver calls these from the thread that called Simulation::run, never concurrently.
#pragma once

#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "solver/scenario.h"
#include "solver/stress.h"

namespace slopesph {

enum class Stage { gravity, shaking, writing, done };
const char* stage_name(Stage stage);

enum class ParticleKind : std::uint8_t { soil = 0, boundary = 1 };

struct Progress {
  Stage stage = Stage::gravity;
  double time = 0.0;            // s, simulated time since the start of the run (gravity included)
  double total_time = 0.0;      // s, gravity duration + shaking duration
  double stage_time = 0.0;      // s since the start of this stage
  double stage_duration = 0.0;  // s
  long step = 0;
  double time_step = 0.0;  // s
  // A strength-reduction run (solver/strength_reduction.h): the trial under way (1-based) and its
  // factor of strength reduction; 0 in a dynamic run. `time` and `total_time` then count the
  // trials' simulated time, the total for the number of trials the bisection is expected to take.
  int trial = 0;
  double trial_factor = 0.0;
  double fraction() const { return total_time > 0.0 ? time / total_time : 0.0; }
};

// Static description of the particles, sent once before the first step.
struct ParticleTable {
  std::vector<Vec2> initial_position;  // m
  std::vector<ParticleKind> kind;
  std::vector<int> material;      // index into material_names (Scenario::materials)
  std::vector<std::string> material_names;
  double spacing = 0.0;           // m
  double smoothing_length = 0.0;  // m
};

// A full snapshot. Time is measured from the start of shaking (frame 0 = after gravity loading).
struct FrameView {
  double time = 0.0;                                // s
  const std::vector<Vec2>* position = nullptr;      // m
  const std::vector<Vec2>* velocity = nullptr;      // m/s, relative to the base
  const std::vector<Vec2>* displacement = nullptr;  // m, relative to the base, since shaking began
  // Pa, tension positive: the effective stress (particles.h); the total is stress - u I.
  const std::vector<Stress>* stress = nullptr;
  const std::vector<double>* plastic_strain = nullptr;  // accumulated plastic shear strain, -
  const std::vector<std::uint8_t>* failed = nullptr;    // 1: on residual strength
  const std::vector<double>* pore_pressure = nullptr;   // Pa, u >= 0; absent: 0 (dry ground)
};

struct RunSnapshot;  // solver/snapshot.h

struct MonitorValue {
  Vec2 displacement;  // m, relative to the base
  Vec2 velocity;      // m/s, relative to the base
  Vec2 acceleration;  // m/s^2, absolute (base acceleration added)
};

// The energy budget of the soil (energy-and-boundaries.md section 2), J per m of out-of-plane
// thickness. Stocks (kinetic, strain) are values at the sample's time; every other member is
// accumulated since shaking began. The balance
//   kinetic + strain - (kinetic + strain at t = 0)
//     = gravity_work + base_work + artificial_stress_work + boundary_work + pore_pressure_work
//       + side_dashpot_work + side_stress_work + base_dashpot_work - rayleigh - viscosity - plastic
// holds to the time-integration error (Simulation's energy_balance_error).
struct Energies {
  double kinetic = 0.0;  // relative motion, 1/2 m |v|^2
  double strain = 0.0;   // elastic strain energy, sum V sigma : C^-1 : sigma / 2
  double gravity_work = 0.0;  // work of gravity, integral of sum m g . v dt (= -potential change)
  double base_work = 0.0;     // work of the base motion's inertial force -m a_g in the base frame
  double plastic = 0.0;       // dissipated by plastic flow, integral of sum V sigma : D^p dt
  double rayleigh = 0.0;      // dissipated by Rayleigh damping (seed eqs. 8-11)
  double viscosity = 0.0;     // dissipated by the artificial viscosity (seed eqs. 12-14)
  // Work of the artificial stress (Gray et al. 2001) on the soil: not a physical force, shown so
  // that the account closes.
  double artificial_stress_work = 0.0;
  // Work of the rigid base's particles on the soil through their stress (boundaries.h): the
  // base is at rest in its frame and its stress follows its own strain during shaking, so this
  // is elastic energy lent to the base and given back, not work created.
  double boundary_work = 0.0;
  // Work of the pore water on the soil skeleton, integral of sum V u div(v) dt (solver/
  // pore_pressure.h): the momentum equation takes the total stress sigma' - u I and the strain
  // energy is the effective stress's, so a given pore pressure does this work (the buoyancy and
  // seepage forces of the water); 0 in dry ground.
  double pore_pressure_work = 0.0;
  // Free-field sides (solver/free_field.h; 0 with roller or periodic sides): the work of the
  // dashpots that tie the side columns to the free field (negative: what they absorb), and of the
  // free field's stress and motion through the ghosts beyond the walls (the shaking the ground
  // beside the slope feeds in).
  double side_dashpot_work = 0.0;
  double side_stress_work = 0.0;
  // Work of a compliant base's dashpots and static reactions on the model (compliant_base.h), in
  // the frame of the outcrop motion: minus the energy radiated into the half-space; 0 on a rigid
  // base.
  double base_dashpot_work = 0.0;
  double damped() const { return rayleigh + viscosity; }  // the former single damping figure
};

struct Sample {
  double time = 0.0;                // s since the start of shaking
  double input_acceleration = 0.0;  // m/s^2, horizontal base acceleration
  Energies energies;
  std::vector<MonitorValue> monitors;  // in the order of Scenario::output.monitors
};

class Observer {
 public:
  virtual ~Observer() = default;
  virtual void on_start(const ParticleTable& /*particles*/) {}
  virtual void on_progress(const Progress& /*progress*/) {}
  virtual void on_frame(const FrameView& /*frame*/) {}
  virtual void on_sample(const Sample& /*sample*/) {}
  // Asked between two steps, every step (so it must be cheap, a clock reading at most): whether
  // to take a snapshot now. `stopping`: the run has been cancelled and stops after this call, so
  // a snapshot now is the last chance to resume it later.
  virtual bool snapshot_due(bool /*stopping*/) { return false; }
  // Only after snapshot_due said yes. The snapshot only reads the state: taking one changes no
  // result.
  virtual void on_snapshot(const RunSnapshot& /*snapshot*/) {}
};

// Cooperative cancellation: the solver checks it every step.
class CancelToken {
 public:
  void cancel() { cancelled_.store(true, std::memory_order_relaxed); }
  bool cancelled() const { return cancelled_.load(std::memory_order_relaxed); }

 private:
  std::atomic<bool> cancelled_{false};
};

}  // namespace slopesph
