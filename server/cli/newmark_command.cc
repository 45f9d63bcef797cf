// slopesph newmark SCENARIO.json --ky K [--downslope -x|+x] [--series]: the Newmark (1965) rigid
// block of yield coefficient K under the scenario's ground motion (newmark/scenario_motion.h), as
// JSON on stdout: the permanent displacement, when sliding starts, each sliding episode, and with
// --series v and u at every sample. Exit 0; 2 with the errors as JSON on stdout for an invalid
// scenario, or one line on stderr when the file cannot be read or the options are wrong.
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "api/scenario_json.h"
#include "newmark/scenario_motion.h"
#include "server/cli/closed_form_input.h"
#include "server/command_line.h"
#include "server/commands.h"

namespace slopesph::cli {

namespace {

constexpr int kInvalid = 2;

struct Options {
  std::string path;
  double yield_coefficient = 0.0;
  std::string downslope = "-x";
  bool series = false;
};

nlohmann::json episodes_json(const newmark::NewmarkResult& result) {
  nlohmann::json episodes = nlohmann::json::array();
  for (const newmark::SlidingEpisode& episode : result.episodes) {
    episodes.push_back({{"start_s", episode.start_s},
                        {"end_s", episode.end_s},
                        {"displacement_m", episode.displacement_m},
                        {"peak_velocity_m_s", episode.peak_velocity_m_s}});
  }
  return episodes;
}

nlohmann::json result_json(const Options& options, const Scenario& scenario,
                           const newmark::NewmarkResult& result) {
  nlohmann::json report = {
      {"method", "Newmark (1965) rigid block, one-directional (downslope only)"},
      {"yield_coefficient", options.yield_coefficient},
      {"gravity_m_s2", scenario.gravity_loading.gravity},
      {"downslope", options.downslope},
      {"permanent_displacement_m", result.permanent_displacement_m},
      {"slid", result.slid},
      {"sliding_start_s", result.slid ? nlohmann::json(result.sliding_start_s) : nlohmann::json()},
      {"episodes", episodes_json(result)}};
  if (options.series) {
    report["time_s"] = result.time_s;
    report["relative_velocity_m_s"] = result.relative_velocity_m_s;
    report["relative_displacement_m"] = result.relative_displacement_m;
  }
  return report;
}

int newmark_parsed(const Options& options) {
  const std::optional<api::ParsedScenario> parsed =
      read_closed_form_scenario("newmark", options.path);
  if (!parsed) return kInvalid;
  const auto downslope = options.downslope == "-x" ? newmark::Downslope::toward_negative_x
                                                   : newmark::Downslope::toward_positive_x;
  const newmark::NewmarkResult result =
      newmark::scenario_sliding_block(*parsed->scenario, options.yield_coefficient, downslope);
  std::cout << result_json(options, *parsed->scenario, result).dump(2) << '\n';
  return 0;
}

}  // namespace

Command add_newmark_command(CLI::App& slopesph) {
  auto options = std::make_shared<Options>();
  CLI::App* newmark = slopesph.add_subcommand(
      "newmark", "the Newmark rigid-block displacement of a scenario's ground motion");
  newmark->add_option("SCENARIO.json", options->path, "the scenario")->type_name("")->required();
  newmark->add_option("--ky", options->yield_coefficient,
                      "yield coefficient k_y: the block slides while the driving acceleration "
                      "exceeds k_y g")
      ->check(kPositive)
      ->required();
  newmark->add_option("--downslope", options->downslope,
                      "the direction the slope's face looks (the parametric slope's: -x)")
      ->check(CLI::IsMember({"-x", "+x"}))
      ->capture_default_str();
  newmark->add_flag("--series", options->series,
                    "add v and u at every sample (time_s, relative_velocity_m_s, "
                    "relative_displacement_m)");
  newmark->footer("Prints the result as JSON and exits 0, or prints the errors and exits 2.");
  return {newmark, [options] { return newmark_parsed(*options); }};
}

}  // namespace slopesph::cli
