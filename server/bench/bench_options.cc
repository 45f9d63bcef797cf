#include "server/bench/bench_options.h"
#include "server/option_values.h"

#include <cstdio>
#include <stdexcept>

namespace slopesph::bench {

namespace {

constexpr const char* kUsage =
    "usage: slopesph bench [--particles N] [--steps S] [--repeat R] [--threads T]\n"
    "                      [--precision double]\n"
    "  Runs the shaking-stage step of the default slope at the spacing giving about N particles\n"
    "  (default 30000), S steps (20) per repetition, R >= 5 timed repetitions (5) after one\n"
    "  warm-up, on T threads (2), and prints one JSON line. Exit 0 when validation passes.\n";

}  // namespace

std::optional<BenchOptions> parse_bench_options(const cli::Arguments& args, bool& help) {
  BenchOptions o;
  help = false;
  try {
    for (std::size_t k = 0; k < args.size(); ++k) {
      const std::string& name = args[k];
      if (name == "--help" || name == "-h") {
        help = true;
        std::fputs(kUsage, stderr);
        return std::nullopt;
      }
      if (k + 1 >= args.size()) throw std::invalid_argument(name + " needs a value");
      const std::string& value = args[++k];
      if (name == "--particles") {
        o.particles = cli::integer_option(name, value, 100, 20'000'000);
      } else if (name == "--steps") {
        o.steps = cli::integer_option(name, value, 1, 1'000'000);
      } else if (name == "--repeat") {
        o.repeat = static_cast<int>(cli::integer_option(name, value, 5, 1000));
      } else if (name == "--threads") {
        o.threads = static_cast<int>(cli::integer_option(name, value, 1, 256));
      } else if (name == "--precision") {
        if (value != "double")
          throw std::invalid_argument("--precision: only 'double' is implemented, got '" + value +
                                      "'");
        o.precision = value;
      } else {
        throw std::invalid_argument("unknown option '" + name + "'");
      }
    }
  } catch (const std::invalid_argument& error) {
    std::fprintf(stderr, "slopesph bench: %s\n%s", error.what(), kUsage);
    return std::nullopt;
  }
  return o;
}

}  // namespace slopesph::bench
