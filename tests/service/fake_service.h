// A whole service context over the fake contract and runner (fake_contract.h), in a scratch
// directory that is removed afterwards: for gtest cases that call route handlers directly.
#pragma once

#include <filesystem>
#include <string>

#include "server/service/service_context.h"
#include "server/service/worker_pool.h"
#include "tests/service/fake_contract.h"
#include "tests/service/service_test_support.h"

namespace slopesph::service::testing {

struct FakeService {
  explicit FakeService(const std::string& kind)
      : directory(scratch_directory(kind)),
        store(directory / "jobs.sqlite3"),
        results(directory / "jobs"),
        events(directory / "logs", stderr),
        pool(store, results, events, fake_runner(log), {}),
        context{.config = {},
                .contract = fake_contract(),
                .store = store,
                .results = results,
                .pool = pool,
                .log = events,
                .tokens = {},
                .requests = {}} {}
  ~FakeService() { std::filesystem::remove_all(directory); }

  std::filesystem::path directory;
  JobStore store;
  ResultStore results;
  FakeRunLog log;   // declared before the pool, whose runner counts into it
  EventLog events;  // before the pool, which logs into it
  WorkerPool pool;
  ServiceContext context;
};

}  // namespace slopesph::service::testing
