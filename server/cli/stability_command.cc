// slopesph stability SCENARIO.json [--kh 0.1,0.2,...] [--max-slices N] [--progress]: limit
// equilibrium of the scenario's slope (stability/limit_equilibrium.h), printed as one JSON
// document; exit 0. A bad scenario: the errors as JSON on stdout, exit 2; a file that is missing
// or not JSON, wrong options, or more work than --max-slices: one line on stderr, exit 2.
// A surveyed outline of 1000 vertices takes seconds and a hostile one minutes: on a terminal (or
// with --progress) each search says on stderr when it is done, so a long one does not look hung.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <functional>
#include <iostream>
#include <limits>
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
  long max_slices = 0;  // 0: no limit
  bool progress = false;
};

// "slopesph stability: search 3 of 10 done, 4.2 s" on stderr after each search.
std::function<void(int, int)> progress_lines() {
  const auto start = std::chrono::steady_clock::now();
  return [start](int done, int total) {
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::fprintf(stderr, "slopesph stability: search %d of %d done, %.1f s\n", done, total, s);
    std::fflush(stderr);
  };
}

int stability_parsed(const Options& options) {
  const std::optional<api::ParsedScenario> parsed =
      read_closed_form_scenario("stability", options.path);
  if (!parsed) return kInvalid;
  if (parsed->scenario->materials.size() != 1) {
    std::fprintf(stderr, "slopesph stability: limit equilibrium covers one soil; this scenario has "
                         "%zu materials\n", parsed->scenario->materials.size());
    return kInvalid;
  }
  stability::LimitEquilibriumOptions analysis;
  analysis.seismic_coefficients = options.kh;
  analysis.max_slices = options.max_slices;
  if (options.progress || ::isatty(STDERR_FILENO) == 1) analysis.on_search_done = progress_lines();
  nlohmann::json answer;
  try {
    answer = results::limit_equilibrium_json(*parsed->scenario, analysis);
  } catch (const stability::WorkBudgetExceeded& over) {
    std::fprintf(stderr, "slopesph stability: %s, above --max-slices; give the outline fewer "
                         "vertices or raise the limit\n", over.what());
    return kInvalid;
  }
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
  stability
      ->add_option("--max-slices", options->max_slices,
                   "stop (exit 2) past this many slices cut by all searches, 0.2-0.45 us each "
                   "(default: no limit; the default slope cuts about 1 million)")
      ->check(CLI::Range(1L, std::numeric_limits<long>::max()));
  stability->add_flag("--progress", options->progress,
                      "a line on stderr after each search (always on a terminal)");
  stability->footer(
      "Prints the factor of safety, critical circle, yield coefficient and pseudo-static factors "
      "(Bishop), and Spencer's factor of safety, interslice force angle and yield coefficient, as "
      "JSON and exits 0, or prints the scenario's errors as JSON and exits 2.");
  return {stability, [options] { return stability_parsed(*options); }};
}

}  // namespace slopesph::cli
