// The SPH strength-reduction factor of safety set beside the limit-equilibrium one, in words a
// screening note can quote. The two describe the same slope, and on a soil whose strength is one
// pair (c, phi) they agree (docs/validation.md, "Strength reduction": +0.8 % on the default slope
// at 2 m). Where they part by more than kAgreement, the summary says why, so that a pipeline
// holding two factors of safety knows which one to use.
#pragma once

#include "solver/scenario.h"
#include "solver/summary.h"

namespace slopesph::results {

// The relative difference |F_sph / F_bishop - 1| beyond which the two are said to disagree: the
// strength-reduction issue's agreement target. The bisection's tolerance (0.02-0.05) and the
// failure criterion's threshold (docs/validation.md) account for a few per cent of it.
inline constexpr double kAgreement = 0.10;

// Adds a warning to `summary` when its strength-reduction factor (bracketed) and Bishop's
// `bishop_factor` disagree:
//  - strength_reduction_progressive_failure: a soil that drops from peak to residual strength
//    (c or phi) fails progressively, between Bishop at peak (an upper bound) and Bishop at
//    residual strength throughout (a lower bound); the message gives the second figure.
//  - strength_reduction_disagrees: a soil of one strength, where the two should agree.
// Nothing for a run without a bracketed strength-reduction answer, or a layered scenario.
void compare_strength_reduction(const Scenario& scenario, double bishop_factor, Summary& summary);

}  // namespace slopesph::results
