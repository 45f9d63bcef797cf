// The limit-equilibrium answer as JSON: what `slopesph stability` prints and
// POST /analyses/limit-equilibrium answers (docs/service.md), from one place.
#pragma once

#include <vector>

#include <nlohmann/json.hpp>

#include "solver/scenario.h"
#include "stability/limit_equilibrium.h"

namespace slopesph::results {

// stability::analyse of the scenario with these options (pseudo-static coefficients, budget), timed:
// method,
// factor_of_safety, critical_circle (centre_x_m, centre_y_m, radius_m, entry and exit points,
// at_domain_edge), yield_coefficient_kh and its circle, pseudo_static, spencer (Spencer's factor
// of safety, interslice force angle and circle, his factor on Bishop's circle, his k_y; each null
// where his method has no solution, with the warning spencer_not_converged; the warning
// spencer_off_bishop_circle when he has none on Bishop's critical circle), warnings,
// trial_circles, slices_cut, elapsed_ms. With no admissible circle: "found": false, the figures and spencer
// null and the warning limit_equilibrium_not_found. Throws stability::WorkBudgetExceeded past
// options.max_slices.
nlohmann::json limit_equilibrium_json(const Scenario& scenario,
                                      const stability::LimitEquilibriumOptions& options);

}  // namespace slopesph::results
