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
  double fraction() const { return total_time > 0.0 ? time / total_time : 0.0; }
};

// Static description of the particles, sent once before the first step.
struct ParticleTable {
  std::vector<Vec2> initial_position;  // m
  std::vector<ParticleKind> kind;
  std::vector<int> material;      // material index (0: the scenario's soil)
  double spacing = 0.0;           // m
  double smoothing_length = 0.0;  // m
};

// A full snapshot. Time is measured from the start of shaking (frame 0 = after gravity loading).
struct FrameView {
  double time = 0.0;                                // s
  const std::vector<Vec2>* position = nullptr;      // m
  const std::vector<Vec2>* velocity = nullptr;      // m/s, relative to the base
  const std::vector<Vec2>* displacement = nullptr;  // m, relative to the base, since shaking began
  const std::vector<Stress>* stress = nullptr;      // Pa, tension positive
  const std::vector<double>* plastic_strain = nullptr;  // accumulated plastic shear strain, -
  const std::vector<std::uint8_t>* failed = nullptr;    // 1: on residual strength
};

struct MonitorValue {
  Vec2 displacement;  // m, relative to the base
  Vec2 velocity;      // m/s, relative to the base
  Vec2 acceleration;  // m/s^2, absolute (base acceleration added)
};

struct Energies {
  double kinetic = 0.0;  // J per m of out-of-plane thickness, relative motion
  double strain = 0.0;   // J/m, elastic strain energy
  double plastic = 0.0;  // J/m, dissipated by plastic flow since shaking began
  double damped = 0.0;   // J/m, dissipated by Rayleigh damping + artificial viscosity since shaking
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
