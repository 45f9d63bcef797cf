// CLI11 (Debian's libcli11-dev) parses the command lines of `slopesph` and its subcommands, and
// of the test servers that share `slopesph serve`'s options; this is what they have in common.
#pragma once

#include <CLI/CLI.hpp>

namespace slopesph::cli {

constexpr int kExitUsage = 2;  // a command line the program cannot use

// The exit code once CLI11 stopped parsing `program`: 0 after --help or --version, printed on
// stdout; kExitUsage after a mistake, printed as "PROGRAM COMMAND: what is wrong" and a hint on
// stderr.
int exit_after(const CLI::App& program, const CLI::ParseError& stop);

// Finite numbers with a lower bound only. CLI::PositiveNumber and CLI::NonNegativeNumber check
// the same bound, but CLI11 2.1.2's message spells out their upper bound, DBL_MAX, in 309 digits,
// and they, like CLI::Range, let "nan" through (every comparison with NaN is false).
extern const CLI::Validator kPositive;     // > 0
extern const CLI::Validator kNonNegative;  // >= 0
// A finite number in [low, high].
CLI::Validator number_in(double low, double high);

}  // namespace slopesph::cli
