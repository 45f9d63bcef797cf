// Built while api/ (parse_scenario) or results/ (run_job) are not implemented in this tree:
// `slopesph serve` says so rather than failing to link.
#include <stdexcept>

#include "server/service/job_runner.h"
#include "server/service/solver_contract.h"

namespace slopesph::service {
namespace {

[[noreturn]] void not_built() {
  throw std::runtime_error(
      "this build has no scenario parser (api/) or job runner (server/results/) yet");
}

}  // namespace

ScenarioContract solver_contract() { not_built(); }
JobRunner make_solver_runner() { not_built(); }

}  // namespace slopesph::service
