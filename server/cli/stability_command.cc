// slopesph stability SCENARIO.json [--kh 0.1,0.2,...]: limit equilibrium of the scenario's slope
// (stability/limit_equilibrium.h), printed as one JSON document; exit 0. A bad scenario: the
// errors as JSON on stdout, exit 2; a file that is missing or not JSON, or wrong options: one
// line on stderr, exit 2.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/scenario_json.h"
#include "server/cli/closed_form_input.h"
#include "server/command_line.h"
#include "server/commands.h"
#include "stability/limit_equilibrium.h"

namespace slopesph::cli {

namespace {

constexpr int kInvalid = 2;

struct Options {
  std::string path;
  std::vector<double> kh = stability::LimitEquilibriumOptions{}.seismic_coefficients;
};

nlohmann::json circle_to_json(const stability::CriticalCircle& c) {
  return {{"centre_x_m", c.circle.centre.x()}, {"centre_y_m", c.circle.centre.y()},
          {"radius_m", c.circle.radius},       {"entry_x_m", c.entry.x()},
          {"entry_y_m", c.entry.y()},          {"exit_x_m", c.exit.x()},
          {"exit_y_m", c.exit.y()}};
}

nlohmann::json result_to_json(const stability::LimitEquilibriumResult& r, double elapsed_ms) {
  nlohmann::json pseudo = nlohmann::json::array();
  for (const stability::PseudoStaticResult& p : r.pseudo_static) {
    pseudo.push_back({{"kh", p.seismic_coefficient},
                      {"factor_of_safety", p.critical.factor_of_safety},
                      {"critical_circle", circle_to_json(p.critical)}});
  }
  return {{"method", r.method},
          {"slices", r.slices},
          {"strength", "peak"},
          {"factor_of_safety", r.critical.factor_of_safety},
          {"critical_circle", circle_to_json(r.critical)},
          {"yield_coefficient_kh", r.yield_coefficient},
          {"yield_critical_circle", circle_to_json(r.yield_critical)},
          {"pseudo_static", pseudo},
          {"trial_circles", r.trial_circles},
          {"elapsed_ms", elapsed_ms}};
}

int stability_parsed(const Options& options) {
  const std::optional<api::ParsedScenario> parsed =
      read_closed_form_scenario("stability", options.path);
  if (!parsed) return kInvalid;
  stability::LimitEquilibriumOptions le;
  le.seismic_coefficients = options.kh;
  const auto start = std::chrono::steady_clock::now();
  const stability::LimitEquilibriumResult result = stability::analyse(*parsed->scenario, le);
  const double elapsed_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  if (!result.found) {
    std::fprintf(stderr, "slopesph stability: no admissible slip circle in this geometry\n");
    return kInvalid;
  }
  std::cout << result_to_json(result, elapsed_ms).dump(2) << '\n';
  return 0;
}

}  // namespace

Command add_stability_command(CLI::App& slopesph) {
  auto options = std::make_shared<Options>();
  CLI::App* stability = slopesph.add_subcommand(
      "stability", "limit equilibrium of a scenario's slope (Bishop's method, circles)");
  stability->add_option("SCENARIO.json", options->path, "the scenario")->type_name("")->required();
  stability
      ->add_option("--kh", options->kh,
                   "horizontal seismic coefficients for pseudo-static factors of safety")
      ->delimiter(',')
      ->check(CLI::Range(0.0, 2.0))
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->capture_default_str();
  stability->footer(
      "Prints the factor of safety, critical circle, yield coefficient and pseudo-static factors "
      "as JSON and exits 0, or prints the scenario's errors as JSON and exits 2.");
  return {stability, [options] { return stability_parsed(*options); }};
}

}  // namespace slopesph::cli
