// slopesph validate SCENARIO.json [--max-particles N] [--max-steps N] [--normalized] | --schema
// Exit 0 with the cost estimate as JSON on stdout; exit 2 with the errors as JSON on stdout; exit 2
// with one line on stderr when the file is missing, is not JSON, or the options are wrong. A valid
// scenario's model warnings (solver/model_warnings.h) go to stderr, one line each, exit 0.
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "api/document_file.h"
#include "api/scenario_json.h"
#include "server/command_line.h"
#include "server/commands.h"
#include "solver/model_warnings.h"

namespace slopesph::cli {

namespace {

constexpr int kInvalid = 2;

struct Options {
  std::string path;
  api::Limits limits;
  bool print_schema = false;
  bool print_normalized = false;
};

int validate_parsed(const Options& options) {
  if (options.print_schema) {
    std::cout << api::scenario_schema().dump(2) << '\n';
    return 0;
  }
  const api::DocumentFile file = api::read_document_file(options.path);
  if (!file.error.empty()) {
    std::fprintf(stderr, "slopesph validate: %s\n", file.error.c_str());
    return kInvalid;
  }
  const api::ParsedScenario parsed = api::parse_scenario(file.document, options.limits);
  if (!parsed.errors.empty()) {
    std::cout << nlohmann::json{{"errors", api::errors_to_json(parsed.errors)}}.dump(
                     2, ' ', false, nlohmann::json::error_handler_t::replace)
              << '\n';
    return kInvalid;
  }
  const nlohmann::json& report =
      options.print_normalized ? parsed.normalized : api::estimate_to_json(parsed.estimate);
  std::cout << report.dump(2) << '\n';
  // The model's warnings, as `slopesph run` prints them: the input is valid, the run would warn.
  for (const Warning& warning : model_warnings(*parsed.scenario))
    std::fprintf(stderr, "slopesph validate: warning [%s]: %s\n", warning.code.c_str(),
                 warning.message.c_str());
  return 0;
}

}  // namespace

Command add_validate_command(CLI::App& slopesph) {
  auto options = std::make_shared<Options>();
  CLI::App* validate =
      slopesph.add_subcommand("validate", "check a scenario and print its cost estimate");
  // Not CLI::ExistingFile: read_document_file says why a file cannot be read, in one line.
  validate->add_option("SCENARIO.json", options->path, "the scenario")->type_name("");
  validate->add_option("--max-particles", options->limits.max_particles, "refuse more particles")
      ->check(kPositive)
      ->capture_default_str();
  validate->add_option("--max-steps", options->limits.max_steps, "refuse more time steps")
      ->check(kPositive)
      ->capture_default_str();
  validate->add_flag("--normalized", options->print_normalized,
                     "print the scenario with every default filled in instead of the estimate");
  validate->add_flag("--schema", options->print_schema,
                     "print the JSON Schema of a scenario instead (no SCENARIO.json needed)");
  validate->callback([options] {
    if (options->path.empty() && !options->print_schema) throw CLI::RequiredError("SCENARIO.json");
  });
  validate->footer(
      "Prints the cost estimate as JSON and exits 0 (the model's warnings, if any, on stderr), or "
      "prints the errors as JSON and exits 2.");
  return {validate, [options] { return validate_parsed(*options); }};
}

}  // namespace slopesph::cli
