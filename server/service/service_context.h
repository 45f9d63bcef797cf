// What the HTTP routes share: configuration, the job and result stores, the workers, tokens and
// counters.
#pragma once

#include <atomic>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <map>
#include <mutex>
#include <string>

#include "api/scenario_json.h"
#include "server/service/auth.h"
#include "server/service/event_log.h"
#include "server/service/job_store.h"
#include "server/service/result_store.h"
#include "server/service/worker_pool.h"

namespace slopesph::service {

// The scenario contract as the routes use it: api::parse_scenario and friends in the server, a
// small fake in tests that exercise the HTTP layer without the solver.
struct ScenarioContract {
  std::function<api::ParsedScenario(const nlohmann::json&, const api::Limits&)> parse;
  std::function<nlohmann::json(const Estimate&)> estimate_json;
  std::function<const nlohmann::json&()> schema;
};

struct ServiceConfig {
  std::filesystem::path data_dir = "data";
  int max_queued = 100;
  std::size_t max_request_bytes = 8u << 20;  // the largest scenario document accepted, bytes
  int retry_after_s = 10;                    // advice sent with 503 when the queue is full
  // /metrics without a token even with --token-file (a scraper that cannot send one): it shows
  // every tenant's job counts, so it needs a token unless this is set.
  bool public_metrics = false;
  api::Limits limits;
};

// HTTP responses by status code, for /metrics.
class RequestCounter {
 public:
  void count(int status);
  std::map<int, long long> snapshot() const;

 private:
  mutable std::mutex mutex_;
  std::map<int, long long> by_status_;
};

struct ServiceContext {
  ServiceConfig config;
  ScenarioContract contract;
  JobStore& store;
  ResultStore& results;
  WorkerPool& pool;
  EventLog& log;
  TokenTable tokens;
  RequestCounter requests;
  int workers = 1;
  std::atomic<bool> ready{false};  // start-up recovery done, workers running
};

}  // namespace slopesph::service
