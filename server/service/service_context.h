// What the HTTP routes share: configuration, the job and result stores, the workers, tokens and
// counters.
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "api/scenario_json.h"
#include "server/service/auth.h"
#include "server/service/event_log.h"
#include "server/service/job_store.h"
#include "server/service/result_store.h"
#include "server/service/executor.h"
#include "server/sweeps/sweep_table.h"

namespace slopesph::service {

// The scenario contract as the routes use it: api::parse_scenario and friends in the server, a
// small fake in tests that exercise the HTTP layer without the solver.
struct ScenarioContract {
  std::function<api::ParsedScenario(const nlohmann::json&, const api::Limits&)> parse;
  std::function<nlohmann::json(const Estimate&)> estimate_json;
  std::function<const nlohmann::json&()> schema;
  // The numbers of the members' summary.json, unit-suffixed, in the sweep table's column order
  // (a strength-reduction run's values too where the members' summaries have them).
  std::function<std::vector<std::string>(const std::vector<sweeps::SweepRow>&)> summary_columns;
  // POST /analyses/limit-equilibrium's answer for a valid scenario (stability/, through
  // results/limit_equilibrium_json.h), its searches cutting at most `max_slices` slices; unset
  // where the service has no analysis (a 503).
  struct AnalysisAnswer {
    nlohmann::json answer;                // the analysis, when `refused` is empty
    std::vector<api::FieldError> refused;  // past the budget: why, with the JSON Pointer to blame
  };
  std::function<AnalysisAnswer(const Scenario&, long max_slices)> limit_equilibrium;
};

struct ServiceConfig {
  std::filesystem::path data_dir = "data";
  int max_queued = 100;
  std::size_t max_request_bytes = 8u << 20;  // the largest scenario document accepted, bytes
  int retry_after_s = 10;                    // advice sent with 503 when the queue is full
  std::size_t max_sweep_members = 500;       // the most jobs one POST /sweeps may make
  // /metrics without a token even with --token-file (a scraper that cannot send one): it shows
  // every tenant's job counts, so it needs a token unless this is set.
  bool public_metrics = false;
  api::Limits limits;
  // The work one POST /analyses/limit-equilibrium may do in its request thread, in slices cut
  // (stability/limit_equilibrium.h: LimitEquilibriumOptions::max_slices; docs/service.md).
  long max_analysis_slices = 20'000'000;
  // And how many may run at once: each holds an HTTP thread and a core for up to seconds, so
  // past this a request is 503 busy with Retry-After, not queued behind the others.
  int max_concurrent_analyses = 2;
};

// HTTP responses by status code, for /metrics. One atomic counter per code, so that counting
// every answer takes no lock that 200 serving threads would queue on.
class RequestCounter {
 public:
  void count(int status);
  std::map<int, long long> snapshot() const;  // the codes counted at least once

 private:
  static constexpr int kFirstCode = 100, kLastCode = 599;
  std::array<std::atomic<long long>, kLastCode - kFirstCode + 1> by_status_{};
  std::atomic<long long> out_of_range_{0};  // counted as code 0
};

struct ServiceContext {
  ServiceConfig config;
  ScenarioContract contract;
  JobStore& store;
  ResultStore& results;
  Executor& pool;  // the local WorkerPool or the SlurmExecutor
  EventLog& log;
  TokenTable tokens;
  RequestCounter requests;
  int workers = 1;
  std::atomic<bool> ready{false};  // start-up recovery done, workers running
  std::atomic<int> analyses_running{0};  // POST /analyses/limit-equilibrium in progress
};

}  // namespace slopesph::service
