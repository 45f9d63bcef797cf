// A stand-in scenario contract and job runner, so the store, the workers and the HTTP layer can
// be tested without the solver. A "scenario" here is any JSON object:
//   {"steps": N, "step_ms": M, "fail": "numerical_instability", "invalid": ["/pointer", ...],
//    "tags": {...}, "warnings": [{"code": ..., "message": ...}, ...]}
// The runner takes N steps of M ms, checks the cancel token every step, writes three files and
// returns the scenario's "warnings" as the run's.
#pragma once

#include <atomic>

#include "server/service/job_runner.h"
#include "server/service/service_context.h"

namespace slopesph::service::testing {

ScenarioContract fake_contract();

// Counts the steps every run has taken, to see that a stopped run really stopped.
struct FakeRunLog {
  std::atomic<long> steps{0};
  // Past its cancellation check: that step will be taken whatever is cancelled meanwhile.
  std::atomic<long> steps_begun{0};
  std::atomic<int> runs_started{0};
};

JobRunner fake_runner(FakeRunLog& log);

}  // namespace slopesph::service::testing
