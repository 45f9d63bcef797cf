// Command line of `slopesph bench`.
#pragma once

#include <optional>
#include <string>

#include "server/commands.h"

namespace slopesph::bench {

struct BenchOptions {
  long particles = 30000;  // target soil + base particles
  long steps = 20;         // steps per timed repetition
  int repeat = 5;          // timed repetitions after one warm-up repetition
  int threads = 2;
  std::string precision = "double";
};

// Parsed options, or nullopt after printing the reason (or the help text) to stderr.
// `help` is set when --help was asked for.
std::optional<BenchOptions> parse_bench_options(const cli::Arguments& args, bool& help);

}  // namespace slopesph::bench
