// slopesph stability SCENARIO.json [--kh 0.1,0.2,...]: limit equilibrium of the scenario's slope
// (stability/limit_equilibrium.h), printed as one JSON document; exit 0. A bad scenario: the
// errors as JSON on stdout, exit 2; a file that is missing or not JSON, or wrong options: one
// line on stderr, exit 2.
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
#include "server/results/limit_equilibrium_json.h"
#include "stability/limit_equilibrium.h"

namespace slopesph::cli {

namespace {

constexpr int kInvalid = 2;

struct Options {
  std::string path;
  std::vector<double> kh = stability::LimitEquilibriumOptions{}.seismic_coefficients;
};

int stability_parsed(const Options& options) {
  const std::optional<api::ParsedScenario> parsed =
      read_closed_form_scenario("stability", options.path);
  if (!parsed) return kInvalid;
  if (parsed->scenario->materials.size() != 1) {
    std::fprintf(stderr, "slopesph stability: limit equilibrium covers one soil; this scenario has "
                         "%zu materials\n", parsed->scenario->materials.size());
    return kInvalid;
  }
  const nlohmann::json answer = results::limit_equilibrium_json(*parsed->scenario, options.kh);
  if (!answer.at("found").get<bool>()) {
    std::fprintf(stderr, "slopesph stability: no admissible slip circle in this geometry\n");
    return kInvalid;
  }
  std::cout << answer.dump(2) << '\n';
  return 0;
}

}  // namespace

Command add_stability_command(CLI::App& slopesph) {
  auto options = std::make_shared<Options>();
  CLI::App* stability = slopesph.add_subcommand(
      "stability",
      "limit equilibrium of a scenario's slope (Bishop's and Spencer's methods, circles)");
  stability->add_option("SCENARIO.json", options->path, "the scenario")->type_name("")->required();
  stability
      ->add_option("--kh", options->kh,
                   "horizontal seismic coefficients for pseudo-static factors of safety")
      ->delimiter(',')
      ->check(number_in(0.0, 2.0))
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->capture_default_str();
  stability->footer(
      "Prints the factor of safety, critical circle, yield coefficient and pseudo-static factors "
      "(Bishop), and Spencer's factor of safety, interslice force angle and yield coefficient, as "
      "JSON and exits 0, or prints the scenario's errors as JSON and exits 2.");
  return {stability, [options] { return stability_parsed(*options); }};
}

}  // namespace slopesph::cli
