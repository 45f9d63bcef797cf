#include "server/bench/bench_options.h"

#include "server/command_line.h"

namespace slopesph::bench {

void add_bench_options(CLI::App& bench, BenchOptions& options) {
  bench
      .add_option("--particles", options.particles,
                  "about this many particles: the spacing of the default slope is chosen for it")
      ->check(CLI::Range(100L, 20'000'000L))
      ->capture_default_str();
  bench.add_option("--steps", options.steps, "steps per timed repetition")
      ->check(CLI::Range(1L, 1'000'000L))
      ->capture_default_str();
  bench.add_option("--repeat", options.repeat, "timed repetitions, after one warm-up")
      ->check(CLI::Range(5, 1000))
      ->capture_default_str();
  bench.add_option("--threads", options.threads, "solver threads")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  bench.add_option("--precision", options.precision, "only double is implemented")
      ->check(CLI::IsMember({"double"}))
      ->capture_default_str();
  bench.footer(
      "Times the shaking-stage step of the default slope and prints one JSON line. Exit 0 when "
      "its validation against the reference loop passes.");
}

}  // namespace slopesph::bench
