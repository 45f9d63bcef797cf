// One SPH simulation of a slope: gravity loading (seed eqs. 18-19), then base shaking.
// Simulation::run calls the named stages in order; Simulation::step is the algorithm of one step.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

#include "solver/observer.h"
#include "solver/scenario.h"
#include "solver/summary.h"

namespace slopesph {

// A run that cannot go on, with where and when: the step, the time and the particle concerned.
class SimulationFailure : public std::runtime_error {
 public:
  SimulationFailure(const std::string& what, long at_step, double at_time, long at_particle)
      : std::runtime_error(what), step(at_step), time(at_time), particle(at_particle) {}
  long step;
  double time;    // s since the start of the run
  long particle;  // index, -1 when not one particle
};

// The run diverged: a NaN/Inf or runaway kinetic energy.
class NumericalInstability : public SimulationFailure {
 public:
  using SimulationFailure::SimulationFailure;
};

// A soil particle left the model: below the rigid base or beyond a side wall, where no boundary
// holds it any more (solver/domain_guard.h); `particle` is the lowest-numbered one outside.
class ParticleLeftDomain : public SimulationFailure {
 public:
  using SimulationFailure::SimulationFailure;
};

// The CancelToken was set; thrown out of run() within one step.
class Cancelled : public std::runtime_error {
 public:
  Cancelled() : std::runtime_error("simulation cancelled") {}
};

struct RunOptions {
  int threads = 1;  // OpenMP threads for this run; results do not depend on it
};

class SimulationImpl;

class Simulation {
 public:
  Simulation(const Scenario& scenario, const RunOptions& options);
  // Continues the run that `snapshot` was taken of (Observer::on_snapshot), which must be of
  // `scenario`: run() then takes bitwise the steps the uninterrupted run takes from there, and
  // reports from there on (no on_start; the frames and samples before it are the observer's
  // own to keep). Throws std::invalid_argument for another scenario's particles.
  Simulation(const Scenario& scenario, const RunOptions& options, const RunSnapshot& snapshot);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // Runs gravity loading then shaking, reporting to `observer`. Throws NumericalInstability,
  // ParticleLeftDomain or Cancelled. Returns the engineering summary.
  Summary run(Observer& observer, const CancelToken& cancel);

  long particle_count() const;  // soil + boundary

 private:
  std::unique_ptr<SimulationImpl> impl_;
};

// Estimates for budgets and `slopesph validate`, without building the particles' state.
struct Estimate {
  long soil_particles = 0;
  long boundary_particles = 0;
  double time_step = 0.0;  // s, first shaking step
  long gravity_steps = 0;
  long shaking_steps = 0;
  double memory_bytes = 0.0;
  double wall_time_s = 0.0;  // rough, on 2 cores
};
Estimate estimate(const Scenario& scenario);

}  // namespace slopesph
