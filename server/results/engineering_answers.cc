#include "server/results/engineering_answers.h"

#include <exception>
#include <string>
#include <utility>

#include "newmark/scenario_motion.h"
#include "server/results/strength_reduction_comparison.h"
#include "stability/limit_equilibrium.h"

namespace slopesph::results {

namespace {

void add_spencer_answers(const stability::SpencerAnswers& spencer, double bishop_factor,
                         Summary& summary) {
  LimitEquilibriumAnswers& answers = summary.limit_equilibrium;
  if (spencer.critical.solution.converged) {
    answers.spencer_factor_of_safety = spencer.critical.solution.factor_of_safety;
    answers.spencer_interslice_angle = spencer.critical.solution.interslice_angle;
  }
  if (spencer.yield.solution.converged)
    answers.spencer_yield_coefficient = spencer.yield.solution.seismic_coefficient;
  for (Warning& warning : stability::spencer_warnings(spencer, bishop_factor))
    summary.warnings.push_back(std::move(warning));
}

}  // namespace

void add_engineering_answers(const Scenario& scenario, Summary& summary) noexcept {
  try {
    stability::LimitEquilibriumOptions options;
    options.seismic_coefficients.clear();  // the summary needs k_y only, one search of its own
    const stability::LimitEquilibriumResult result = stability::analyse(scenario, options);
    if (!result.found) {
      summary.warnings.push_back(
          {"limit_equilibrium_not_found",
           "no admissible circular slip surface in this geometry: no factor of safety, k_y or "
           "Newmark displacement"});
      return;
    }
    summary.warnings.insert(summary.warnings.end(), result.warnings.begin(),
                            result.warnings.end());
    LimitEquilibriumAnswers& answers = summary.limit_equilibrium;
    answers.factor_of_safety = result.critical.factor_of_safety;
    answers.yield_coefficient = result.yield_coefficient;
    answers.circle_centre = result.critical.circle.centre;
    answers.circle_radius = result.critical.circle.radius;
    add_spencer_answers(result.spencer, result.critical.factor_of_safety, summary);
    compare_strength_reduction(scenario, result.critical.factor_of_safety, summary);
    // A strength-reduction run applies no ground motion: no displacement under one.
    if (result.yield_coefficient > 0.0 && !summary.strength_reduction.present) {
      answers.newmark_displacement =
          newmark::scenario_sliding_block(scenario, result.yield_coefficient)
              .permanent_displacement_m;
    }
  } catch (const std::exception& error) {
    summary.warnings.push_back({"limit_equilibrium_failed",
                                std::string("the limit-equilibrium answers could not be "
                                            "computed: ") + error.what()});
  }
}

}  // namespace slopesph::results
