#include "server/results/limit_equilibrium_json.h"

#include <chrono>
#include <utility>

#include "stability/limit_equilibrium.h"

namespace slopesph::results {

namespace {

nlohmann::json circle_to_json(const stability::CriticalCircle& c) {
  return {{"centre_x_m", c.circle.centre.x()}, {"centre_y_m", c.circle.centre.y()},
          {"radius_m", c.circle.radius},       {"entry_x_m", c.entry.x()},
          {"entry_y_m", c.entry.y()},          {"exit_x_m", c.exit.x()},
          {"exit_y_m", c.exit.y()},            {"at_domain_edge", c.at_domain_edge}};
}

nlohmann::json warnings_to_json(const std::vector<Warning>& warnings) {
  nlohmann::json list = nlohmann::json::array();
  for (const Warning& w : warnings) list.push_back({{"code", w.code}, {"message", w.message}});
  return list;
}

constexpr double kDegreesPerRadian = 57.29577951308232;

// A Spencer figure, or null where Spencer's method has no solution (the warning says why).
nlohmann::json spencer_value(const stability::SpencerSolution& s, double value) {
  return s.converged ? nlohmann::json(value) : nlohmann::json(nullptr);
}

nlohmann::json spencer_to_json(const stability::SpencerAnswers& a) {
  const stability::SpencerSolution& on_bishop = a.on_bishop_circle;
  const stability::SpencerSolution& statics = a.critical.solution;
  const stability::SpencerSolution& yield = a.yield.solution;
  return {{"method", "spencer"},
          {"factor_of_safety", spencer_value(statics, statics.factor_of_safety)},
          {"interslice_force_angle_deg",
           spencer_value(statics, statics.interslice_angle * kDegreesPerRadian)},
          {"critical_circle", statics.converged ? circle_to_json(a.critical.critical) : nullptr},
          {"bishop_circle_factor_of_safety", spencer_value(on_bishop, on_bishop.factor_of_safety)},
          {"bishop_circle_interslice_force_angle_deg",
           spencer_value(on_bishop, on_bishop.interslice_angle * kDegreesPerRadian)},
          {"yield_coefficient_kh", spencer_value(yield, yield.seismic_coefficient)},
          {"yield_interslice_force_angle_deg",
           spencer_value(yield, yield.interslice_angle * kDegreesPerRadian)},
          {"yield_critical_circle", yield.converged ? circle_to_json(a.yield.critical) : nullptr}};
}

nlohmann::json result_to_json(const stability::LimitEquilibriumResult& r) {
  std::vector<Warning> warnings = r.warnings;
  for (Warning& w : stability::spencer_warnings(r.spencer, r.critical.factor_of_safety))
    warnings.push_back(std::move(w));
  nlohmann::json pseudo = nlohmann::json::array();
  for (const stability::PseudoStaticResult& p : r.pseudo_static) {
    pseudo.push_back({{"kh", p.seismic_coefficient},
                      {"factor_of_safety", p.critical.factor_of_safety},
                      {"critical_circle", circle_to_json(p.critical)}});
  }
  return {{"method", r.method},
          {"slices", r.slices},
          {"strength", "peak"},
          {"found", true},
          {"factor_of_safety", r.critical.factor_of_safety},
          {"critical_circle", circle_to_json(r.critical)},
          {"yield_coefficient_kh", r.yield_coefficient},
          {"yield_critical_circle", circle_to_json(r.yield_critical)},
          {"pseudo_static", pseudo},
          {"spencer", spencer_to_json(r.spencer)},
          {"warnings", warnings_to_json(warnings)},
          {"trial_circles", r.trial_circles}};
}

nlohmann::json not_found_to_json(const stability::LimitEquilibriumResult& r) {
  return {{"method", r.method},
          {"slices", r.slices},
          {"strength", "peak"},
          {"found", false},
          {"factor_of_safety", nullptr},
          {"critical_circle", nullptr},
          {"yield_coefficient_kh", nullptr},
          {"yield_critical_circle", nullptr},
          {"pseudo_static", nlohmann::json::array()},
          {"spencer", nullptr},
          {"warnings", warnings_to_json({{"limit_equilibrium_not_found",
                                          "no admissible circular slip surface in this "
                                          "geometry"}})},
          {"trial_circles", r.trial_circles}};
}

}  // namespace

nlohmann::json limit_equilibrium_json(const Scenario& scenario,
                                      const stability::LimitEquilibriumOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const stability::LimitEquilibriumResult result = stability::analyse(scenario, options);
  const double elapsed_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  nlohmann::json answer = result.found ? result_to_json(result) : not_found_to_json(result);
  answer["slices_cut"] = result.slices_cut;
  answer["elapsed_ms"] = elapsed_ms;
  return answer;
}

}  // namespace slopesph::results
