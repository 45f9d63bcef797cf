// slopesph: thin dispatcher over the subcommands in server/commands.h.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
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

// OpenMP threads that spin at a barrier waste their time slice when another process wants the
// core: on the 2-core machine, with one other busy process, a 30k-particle step took 10.1 ms
// spinning against 4.4 ms sleeping (2.3x), while alone sleeping costs 10 % (2.16 against
// 1.95 ms; server/bench/compare_binaries.py, docs/performance.md). A job service shares its
// machine with its own HTTP threads and other jobs, so every command but the benchmark sleeps at
// barriers unless OMP_WAIT_POLICY says otherwise. libgomp reads the variable once, when it is
// loaded, so the default is set by running this program again with it.
void prefer_passive_openmp_wait(const std::string& command, char** argv) {
  if (command == "bench" || std::getenv("OMP_WAIT_POLICY") != nullptr) return;
  if (setenv("OMP_WAIT_POLICY", "passive", 1) != 0) return;
  execv("/proc/self/exe", argv);  // returns only if it failed: then go on as we are
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    print_usage(stderr);
    return 2;
  }
  const std::string command = argv[1];
  prefer_passive_openmp_wait(command, argv);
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
