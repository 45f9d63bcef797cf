// slopesph: thin dispatcher over the subcommands in server/commands.h.
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "server/commands.h"
#include "slopesph_version.h"

namespace {

// To stdout when asked for (--help), to stderr after a mistake.
void print_usage(std::FILE* to) {
  std::fputs(
      "usage: slopesph <command> [options]   (slopesph --version: version and commit)\n"
      "  serve     run the HTTP job service (OGC API - Processes)\n"
      "  run       run one scenario to result files: slopesph run SCENARIO.json --out DIR\n"
      "  validate  check a scenario and print its cost estimate: slopesph validate SCENARIO.json\n"
      "            (--normalized: with defaults filled in; --schema: the JSON Schema)\n"
      "  bench     benchmark the solver step, one JSON line per run\n"
      "Run 'slopesph <command> --help' for the options of a command.\n",
      to);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    print_usage(stderr);
    return 2;
  }
  const std::string command = argv[1];
  const slopesph::cli::Arguments args(argv + 2, argv + argc);
  try {
    if (command == "run") return slopesph::cli::run_command(args);
    if (command == "validate") return slopesph::cli::validate_command(args);
    if (command == "bench") return slopesph::cli::bench_command(args);
    if (command == "serve") return slopesph::cli::serve_command(args);
    if (command == "--help" || command == "-h" || command == "help") {
      print_usage(stdout);
      return 0;
    }
    if (command == "--version" || command == "version") {
      std::printf("slopesph %s (commit %s)\n", SLOPESPH_VERSION, SLOPESPH_GIT_COMMIT);
      return 0;
    }
  } catch (const std::exception& error) {
    std::fprintf(stderr, "slopesph %s: %s\n", command.c_str(), error.what());
    return 1;
  }
  std::fprintf(stderr, "slopesph: unknown command '%s'\n", command.c_str());
  print_usage(stderr);
  return 2;
}
