// `slopesph serve`: the job service with the real scenario contract and solver.
#include "server/service/job_runner.h"
#include "server/service/serve_options.h"
#include "server/service/service_runtime.h"
#include "server/service/solver_contract.h"

#include <cstdio>
#include <stdexcept>

#include "server/commands.h"

namespace slopesph::cli {

int serve_command(const Arguments& args) {
  service::ServeOptions options;
  try {
    options = service::parse_serve_options(args);
  } catch (const std::invalid_argument& error) {
    std::fprintf(stderr, "slopesph serve: %s\n%s", error.what(), service::kServeUsage);
    return 2;
  }
  if (options.help) {
    std::fputs(service::kServeUsage, stdout);
    return 0;
  }
  try {
    return service::run_service(options, service::solver_contract(), service::make_solver_runner());
  } catch (const std::invalid_argument& error) {
    std::fprintf(stderr, "slopesph serve: %s\n", error.what());
    return 2;
  }
}

}  // namespace slopesph::cli
