#include "server/service/solver_contract.h"

#include "server/results/limit_equilibrium_json.h"
#include "server/results/summary_fields.h"
#include "stability/limit_equilibrium.h"

namespace slopesph::service {

namespace {

// Past the budget, the outline is what to change: the slices a search cuts grow with the vertices
// a slip mass spans and the masses a circle cuts (a comb of teeth cuts one in each).
api::FieldError over_budget(const Scenario& scenario, const stability::WorkBudgetExceeded& over) {
  const bool polygon = scenario.geometry.type == Geometry::Type::polygon;
  const std::string outline =
      polygon ? "this outline of " + std::to_string(scenario.geometry.vertices.size()) + " vertices"
              : "this outline";
  return {polygon ? "/geometry/vertices_m" : "/geometry",
          "the limit-equilibrium searches need more than " + std::to_string(over.max_slices) +
              " slices, this server's limit for an analysis in the request (--max-analysis-slices;"
              " " + std::to_string(over.searches_done) + " of " + std::to_string(over.searches) +
              " searches were done) for " + outline + "; give it fewer vertices (a slip mass has "
              "a slice at each one it spans), or run `slopesph stability`, which has no limit"};
}

ScenarioContract::AnalysisAnswer limit_equilibrium(const Scenario& scenario, long max_slices) {
  stability::LimitEquilibriumOptions options;
  options.max_slices = max_slices;
  try {
    return {results::limit_equilibrium_json(scenario, options), {}};
  } catch (const stability::WorkBudgetExceeded& over) {
    return {nullptr, {over_budget(scenario, over)}};
  }
}

}  // namespace

ScenarioContract solver_contract() {
  return {.parse = [](const nlohmann::json& document,
                      const api::Limits& limits) { return api::parse_scenario(document, limits); },
          .estimate_json = [](const Estimate& estimate) { return api::estimate_to_json(estimate); },
          .schema = []() -> const nlohmann::json& { return api::scenario_schema(); },
          .summary_columns =
              [](const std::vector<sweeps::SweepRow>& rows) {
                return results::summary_field_names(
                    sweeps::any_summary_has(rows, results::kStrengthReductionFactorName));
              },
          .limit_equilibrium = limit_equilibrium};
}

}  // namespace slopesph::service
