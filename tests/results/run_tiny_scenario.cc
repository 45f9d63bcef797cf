// Test helper: runs the tiny slope scenario through run_job into DIR (result.h5, result.xdmf,
// summary.json), as `slopesph run` does, for the python reader test.
#include <cstdio>
#include <exception>

#include "server/results/run_job.h"
#include "solver/simulation.h"
#include "tests/results/tiny_scenario.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fputs("usage: run_tiny_scenario DIR\n", stderr);
    return 2;
  }
  using namespace slopesph;
  try {
    results::JobOptions options;
    options.threads = 1;
    results::run_job(testing::tiny_slope_scenario(), R"({"name": "tiny-slope"})", argv[1], options,
                     CancelToken{});
  } catch (const std::exception& error) {
    std::fprintf(stderr, "run_tiny_scenario: %s\n", error.what());
    return 1;
  }
  return 0;
}
