#include "server/service/solver_contract.h"

#include "server/results/limit_equilibrium_json.h"
#include "server/results/summary_fields.h"
#include "stability/limit_equilibrium.h"

namespace slopesph::service {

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
          .limit_equilibrium =
              [](const Scenario& scenario) {
                return results::limit_equilibrium_json(
                    scenario, stability::LimitEquilibriumOptions{}.seismic_coefficients);
              }};
}

}  // namespace slopesph::service
