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

// The shaking stage's budget from the energies at its start and end (observer.h):
//   work in = gravity + base + artificial stress + boundary work,
//   stored = change of kinetic + strain energy, dissipated = Rayleigh + viscosity + plastic,
//   balance_error = |work in - stored - dissipated| / scale, with scale the larger of |work in|
//   and |stored| + dissipated (the energy that moved), and at least 1e-6 of the energy stored
//   at the start, so that a slope at rest does not divide round-off by round-off.
EnergyBudget energy_budget(const Energies& start, const Energies& end, double loading_damping);

// The warnings a finished run's summary calls for (codes: energy_balance, artificial_stress_work,
// csph_fallbacks, gravity_equilibrium).
std::vector<Warning> trust_warnings(const Summary& summary, const Scenario& scenario,
                                    std::size_t soil_particles);

}  // namespace slopesph
