// slopesph validate SCENARIO.json [--max-particles N] [--max-steps N] [--normalized] | --schema
// Exit 0 with the cost estimate as JSON on stdout; exit 2 with the errors as JSON on stdout; exit 2
// with one line on stderr when the file is missing, is not JSON, or the options are wrong.
#include <charconv>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>

#include "api/document_file.h"
#include "api/scenario_json.h"
#include "server/commands.h"

namespace slopesph::cli {

namespace {

constexpr int kInvalid = 2;

const char* const kUsage =
    "usage: slopesph validate SCENARIO.json [--max-particles N] [--max-steps N] [--normalized]\n"
    "       slopesph validate --schema   (print the JSON Schema of a scenario)\n"
    "Prints the cost estimate as JSON and exits 0, or prints the errors as JSON and exits 2.\n"
    "  --normalized  print the scenario with every default filled in instead of the estimate\n";

struct Options {
  std::string path;
  api::Limits limits;
  bool print_schema = false;
  bool print_normalized = false;
  bool help = false;
};

std::optional<long> positive_count(const std::string& text) {
  long value = 0;
  const char* end = text.data() + text.size();
  const auto [stop, status] = std::from_chars(text.data(), end, value);
  if (status != std::errc() || stop != end || value <= 0) return std::nullopt;
  return value;
}

// Returns an error sentence, or "" when the arguments are fine.
std::string parse_options(const Arguments& args, Options& options) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg == "--help" || arg == "-h") {
      options.help = true;
    } else if (arg == "--normalized") {
      options.print_normalized = true;
    } else if (arg == "--schema") {
      options.print_schema = true;
    } else if (arg == "--max-particles" || arg == "--max-steps") {
      if (i + 1 == args.size()) return arg + " needs a value";
      const std::optional<long> value = positive_count(args[++i]);
      if (!value) return arg + " needs a positive integer, got '" + args[i] + "'";
      (arg == "--max-particles" ? options.limits.max_particles : options.limits.max_steps) = *value;
    } else if (!arg.empty() && arg[0] == '-') {
      return "unknown option '" + arg + "'";
    } else if (!options.path.empty()) {
      return "give one scenario file, got '" + options.path + "' and '" + arg + "'";
    } else {
      options.path = arg;
    }
  }
  if (options.path.empty() && !options.help && !options.print_schema) return "give a scenario file";
  return "";
}

}  // namespace

int validate_command(const Arguments& args) {
  Options options;
  if (const std::string problem = parse_options(args, options); !problem.empty()) {
    std::fprintf(stderr, "slopesph validate: %s\n%s", problem.c_str(), kUsage);
    return kInvalid;
  }
  if (options.help) {
    std::fputs(kUsage, stdout);
    return 0;
  }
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
  return 0;
}

}  // namespace slopesph::cli
