// `slopesph serve`: the job service with the real scenario contract and solver.
#include "server/service/job_runner.h"
#include "server/service/serve_options.h"
#include "server/service/service_runtime.h"
#include "server/service/solver_contract.h"

#include <cstdio>
#include <memory>
#include <stdexcept>

#include "server/command_line.h"
#include "server/commands.h"

namespace slopesph::cli {

namespace {

int serve_parsed(const service::ServeOptions& options) {
  try {
    return service::run_service(options, service::solver_contract(), service::make_solver_runner());
  } catch (const std::invalid_argument& error) {
    std::fprintf(stderr, "slopesph serve: %s\n", error.what());
    return kExitUsage;
  }
}

}  // namespace

Command add_serve_command(CLI::App& slopesph) {
  auto options = std::make_shared<service::ServeOptions>();
  CLI::App* serve =
      slopesph.add_subcommand("serve", "run the HTTP job service (OGC API - Processes)");
  service::add_serve_options(*serve, *options);
  return {serve, [options] { return serve_parsed(*options); }};
}

}  // namespace slopesph::cli
