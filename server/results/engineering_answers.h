// The closed-form answers written beside every SPH result: the limit-equilibrium factor of
// safety, critical circle and yield coefficient (stability/, Bishop's simplified method; and
// Spencer's factor of safety, interslice force angle and yield coefficient) and the
// Newmark (1965) rigid-block displacement at that yield coefficient (newmark/); for a
// strength-reduction run, why its factor of safety and Bishop's differ where they do.
#pragma once

#include "solver/scenario.h"
#include "solver/summary.h"

namespace slopesph::results {

// Fills summary.limit_equilibrium; a slope with no admissible circle gets a warning instead of
// numbers. Never throws: these answers must not cost the SPH result.
void add_engineering_answers(const Scenario& scenario, Summary& summary) noexcept;

}  // namespace slopesph::results
