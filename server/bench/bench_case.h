// The benchmark case: the default slope (seed Figure 2) at the spacing that gives about N real
// particles, started from a geostatic stress field with a shear-wave-like velocity field so that
// every term of a shaking-stage step (CSPH, plastic return, viscosity, damping) does real work.
#pragma once

#include <cstdint>

#include "solver/scenario.h"
#include "solver/simulation_impl.h"

namespace slopesph::bench {

// Spacing dp at which the default slope holds about `particles` soil + base particles.
double spacing_for(long particles, const Scenario& base);

// The default scenario with 5 % Rayleigh damping (1-10 Hz) and the given spacing.
Scenario bench_scenario(double spacing);

// Geostatic stress sigma_yy = -rho g depth, sigma_xx = sigma_zz = K0 sigma_yy, and a smooth
// horizontal velocity field with small deterministic noise (fixed seed).
void prepare_shaking_state(SimulationImpl& sim);

// Drives the shaking stage as simulation_run.cc does: stable step, a_g(t) in the base frame.
class ShakingDriver {
 public:
  explicit ShakingDriver(SimulationImpl& sim);
  void first_evaluation();
  void steps(long count);
  // One step with Rayleigh damping off: its stress part is the stresses' alone, which the
  // validation's reference loop computes (the damping stress rides in it when on, forces.h).
  void undamped_step();
  double time() const { return time_; }

 private:
  Forcing forcing_at(double t) const;

  SimulationImpl& sim_;
  double time_;  // s since the start of shaking
};

// FNV-1a over the bytes of positions, velocities, stresses and accelerations of real particles:
// equal checksums mean bitwise equal states.
std::uint64_t state_checksum(const Particles& p);

}  // namespace slopesph::bench
