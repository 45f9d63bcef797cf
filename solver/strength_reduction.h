// The factor of safety by strength reduction with the SPH solver (Zienkiewicz, Humpheson & Lewis
// 1975; Griffiths & Lane 1999, Geotechnique 49(3) 387-403; for SPH: Bui, Fukagawa, Sako & Wells
// 2011, Geotechnique 61(7) 565-574). A trial of factor F loads the slope by gravity (seed eqs.
// 18-19, the scenario's ramp and velocity damping) with the reduced strength
//   c_F = c / F,  tan(phi_F) = tan(phi) / F                  (Griffiths & Lane 1999, eq. 1)
// for the peak and the residual strength alike, then holds full gravity for `hold` s. The factor
// of safety is the F that separates standing trials from failing ones, found by bisection.
//
// Failure criterion: the crest (the `crest_edge` landmark's particle) moves more than
// `failure_displacement` during the hold, or the trial diverges (a NumericalInstability, a
// particle leaving the model). Why the crest during the hold: the velocity damping of seed eq. 19
// (time constant dt / xi, about 0.1 s at 2 m) brings a slope that can carry its weight to rest
// within a fraction of a second once gravity is full, whatever its elastic settlement during the
// ramp (2 cm at the crest of the default slope): its crest then moves by about 1e-4 m in a 1 s
// hold. A slope without a statically admissible stress field keeps sliding at the damped
// terminal speed a dt / xi for a net acceleration a, and the displacement in the hold grows with
// F - F_s from zero (default slope at 2 m, peak strength: 0.003, 0.008, 0.015 m at F = 1.5,
// 1.55, 1.6). The default 0.01 m in 1 s, a crest still moving at 1 cm/s, stands for a net
// acceleration of about 0.05 m/s^2 at 2 m (0.5 % of g). Kinetic energy was not used: the damping
// keeps it small in both cases and, in a standing slope, its decay stops at a floor set by the
// lattice's noise, so a ratio of it does not separate the two as cleanly.
//
// Residual strength and tension: the seed's strength drop at first yield (and the optional
// softening) stays as it is, from peak / F to residual / F. The tension cut-off sigma_t is a
// strength too and is divided by F; the Mohr-Coulomb apex c cot(phi), which caps it, is left
// unchanged by the reduction (c / F over tan(phi) / F).
#pragma once

#include <vector>

#include "solver/observer.h"
#include "solver/scenario.h"
#include "solver/simulation.h"
#include "solver/summary.h"

namespace slopesph {

// `material` with every strength divided by `factor` (> 0) as above.
Material reduced_strength(const Material& material, double factor);

// The particles at the end of a trial, with displacements since the start of loading.
struct TrialState {
  std::vector<Vec2> start, position, velocity, displacement;  // m, m/s, m
  std::vector<Stress> stress;                                 // Pa
  std::vector<double> plastic_strain;                         // -
  std::vector<std::uint8_t> failed;
  std::vector<double> pore_pressure;                          // Pa
  FrameView frame(double time) const {
    return {time,    &position,       &velocity, &displacement, &stress, &plastic_strain,
            &failed, &pore_pressure};
  }
};

struct StrengthReductionResult {
  StrengthReductionAnswer answer;  // present
  // The failure mechanism: the summary (slip surface, sheared soil, crest figures, measured from
  // the start of loading) and the particles of the trial at failed_factor, the failing trial
  // nearest the limit state; empty summary when no trial failed or the nearest one diverged.
  Summary mechanism;
  bool has_mechanism = false;
  TrialState mechanism_state;
  double trial_duration = 0.0;  // s simulated per trial: the ramp plus the hold
};

// Runs the bisection of scenario.strength_reduction on `scenario` (its ground motion is not
// used). `observer` is told the particle table once (on_start) and progress with the trial
// number; frames and samples are not sent. Throws Cancelled.
StrengthReductionResult run_strength_reduction(const Scenario& scenario, const RunOptions& options,
                                               Observer& observer, const CancelToken& cancel);

// One trial of `factor` alone (no progress reports): for tests and studies of the criterion.
StrengthTrial run_strength_trial(const Scenario& scenario, double factor, const RunOptions& options,
                                 const CancelToken& cancel);

// The number of trials the bisection takes for `settings` when the range brackets the factor.
int expected_trials(const StrengthReduction& settings);

}  // namespace slopesph
