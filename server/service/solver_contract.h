// The real scenario contract (api/) for the routes; the real runner is make_solver_runner().
#pragma once

#include "server/service/service_context.h"

namespace slopesph::service {

// Throws std::runtime_error when this build has no scenario contract or job runner yet.
ScenarioContract solver_contract();

}  // namespace slopesph::service
