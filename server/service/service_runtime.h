// The life of a serving process: refuse an open bind without tokens, open the store, start HTTP,
// recover interrupted jobs, start the workers, then wait for SIGTERM/SIGINT and stop in order.
// The contract and the runner are parameters so that tests can serve with a fake solver.
#pragma once

#include "server/service/job_runner.h"
#include "server/service/serve_options.h"
#include "server/service/service_context.h"

namespace slopesph::service {

// Returns the exit code (0 after a signal). Throws std::invalid_argument for a refused
// configuration, std::runtime_error when the port or the store cannot be opened.
int run_service(const ServeOptions& options, ScenarioContract contract, JobRunner runner);

}  // namespace slopesph::service
