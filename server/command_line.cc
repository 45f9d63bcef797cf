#include "server/command_line.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>

namespace slopesph::cli {

namespace {

// "slopesph run" for a mistake in run's options: the subcommands CLI11 had entered.
std::string command_path(const CLI::App& program) {
  std::string path = program.get_name();
  for (const CLI::App* command = &program; !command->get_subcommands().empty();) {
    command = command->get_subcommands().front();
    path += " " + command->get_name();
  }
  return path;
}

CLI::Validator number_validator(const std::function<bool(double)>& accepts, const std::string& name,
                                const std::string& needs) {
  return CLI::Validator(
      [accepts, needs](std::string& text) -> std::string {
        char* end = nullptr;
        const double value = std::strtod(text.c_str(), &end);
        // Finite only: strtod reads "nan" and "inf", which no option means.
        if (!text.empty() && *end == '\0' && std::isfinite(value) && accepts(value)) return "";
        return "needs " + needs + ", got '" + text + "'";
      },
      name);
}

}  // namespace

const CLI::Validator kPositive =
    number_validator([](double value) { return value > 0; }, "POSITIVE", "a number > 0");
const CLI::Validator kNonNegative =
    number_validator([](double value) { return value >= 0; }, "NONNEGATIVE", "a number >= 0");

CLI::Validator number_in(double low, double high) {
  const std::string range = "[" + CLI::detail::to_string(low) + ", " +
                            CLI::detail::to_string(high) + "]";
  return number_validator([low, high](double value) { return value >= low && value <= high; },
                          "FLOAT in " + range, "a number in " + range);
}

int exit_after(const CLI::App& program, const CLI::ParseError& stop) {
  if (stop.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return program.exit(stop);
  const std::string path = command_path(program);
  std::fprintf(stderr, "%s: %s\nRun '%s --help' for usage.\n", path.c_str(), stop.what(),
               path.c_str());
  return kExitUsage;
}

}  // namespace slopesph::cli
