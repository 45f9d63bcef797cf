// Command line of `slopesph bench`.
#pragma once

#include <string>

namespace CLI {
class App;
}

namespace slopesph::bench {

struct BenchOptions {
  long particles = 30000;  // target soil + base particles
  long steps = 20;         // steps per timed repetition
  int repeat = 5;          // timed repetitions after one warm-up repetition
  int threads = 2;
  std::string precision = "double";
};

// Adds the options of `slopesph bench` to `bench`, which parses them into `options`.
void add_bench_options(CLI::App& bench, BenchOptions& options);

}  // namespace slopesph::bench
