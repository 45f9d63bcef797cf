// The subcommands of the `slopesph` executable. Each returns the process exit code.
#pragma once

#include <string>
#include <vector>

namespace slopesph::cli {

using Arguments = std::vector<std::string>;

int run_command(const Arguments& args);       // server/cli/run_command.cc
int validate_command(const Arguments& args);  // server/cli/validate_command.cc
int bench_command(const Arguments& args);     // server/bench/bench_command.cc
int serve_command(const Arguments& args);     // server/service/serve_command.cc

}  // namespace slopesph::cli
