// What a user must know before trusting a run's figures: the closure of its energy budget and
// the warnings the summary and the job status carry (summary.h). A pipeline must never get a
// wrong number without one.
#pragma once

#include <cstddef>
#include <vector>

#include "solver/observer.h"
#include "solver/scenario.h"
#include "solver/summary.h"

namespace slopesph {

// Warn when the budget misses by more than this fraction of the energy that moved.
constexpr double kEnergyWarningError = 0.10;
// Warn when the artificial stress, a numerical device, did more than this fraction of the work.
constexpr double kArtificialWorkShare = 0.05;
// Warn when more than this fraction of particle-steps fell back to the uncorrected gradient.
constexpr double kFallbackShare = 1e-4;
// Warn when gravity loading ended with this much kinetic energy per unit work of gravity.
constexpr double kEquilibriumRatio = 1e-3;

// The shaking stage's budget from the energies at its start and at time t (observer.h):
//   work in = gravity + base + artificial stress + boundary + base dashpot work,
//   stored = change of kinetic + strain energy, dissipated = Rayleigh + viscosity + plastic,
//   residual = work in - stored - dissipated.
EnergyBudget energy_budget(const Energies& start, const Energies& now, double loading_damping);

// The balance error of a run: the largest |residual| over the samples of the shaking divided by
// the largest energy that moved, max(|work in|, |stored| + dissipated), at least 1e-6 of the
// energy stored at the start (so a slope at rest does not divide round-off by round-off). Over
// time rather than at the end: an undamped elastic slope gives back to the base most of what it
// took, so the final work in is a small difference of large works and would magnify any miss.
class BalanceTracker {
 public:
  // What the tracker has seen so far (a run's snapshot carries it, solver/snapshot.h).
  struct State {
    Energies start;
    double largest_residual = 0.0, largest_scale = 0.0;  // J/m
  };
  explicit BalanceTracker(const Energies& start) { state_.start = start; }
  explicit BalanceTracker(const State& state) : state_(state) {}
  void add(const Energies& now);
  double error() const;
  const State& state() const { return state_; }

 private:
  State state_;
};

// The warnings a finished run's summary calls for (codes: energy_balance, artificial_stress_work,
// csph_fallbacks, gravity_equilibrium, slip_surface_at_wall (not for a free-field side whose
// column failed), free_field_failed (the level ground beside the model fails, or beside roller
// walls would: Summary::free_field_failure),
// pore_pressure_drained: a water table under shaking, whose pore pressures stay drained; and
// those of the model the input builds, model_warnings.h).
std::vector<Warning> trust_warnings(const Summary& summary, const Scenario& scenario,
                                    std::size_t soil_particles);

}  // namespace slopesph
