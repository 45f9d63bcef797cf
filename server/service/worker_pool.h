// N worker threads, separate from the HTTP threads, each running one job at a time with T solver
// threads. The queue itself is the job store (accepted jobs, oldest first), so a queued job
// survives any crash. A watchdog enforces the per-job wall-time limit; DELETE and shutdown stop a
// running solver through its CancelToken.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "server/service/job_runner.h"
#include <functional>

#include "server/service/job_store.h"

namespace slopesph::service {

struct PoolOptions {
  int workers = 1;
  int threads_per_job = 1;
  double job_timeout_s = 0.0;          // 0: no limit
  std::filesystem::path results_root;  // DATA/jobs
  double progress_write_interval_s = 1.0;
};

struct PoolStatistics {
  int running = 0;
  double solver_steps_per_second = 0.0;  // summed over the running jobs
  std::int64_t solver_steps_total = 0;   // since this server started
};

class WorkerPool {
 public:
  WorkerPool(JobStore& store, JobRunner runner, PoolOptions options);
  ~WorkerPool();  // stops
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  // Removes stale partial results and starts the workers (after start-up recovery).
  void start();
  // Stops the running solvers (their jobs go back to the queue) and joins every thread.
  void stop();
  // Wakes an idle worker: a job was queued.
  void notify_submitted();

  // Dismisses a job: dequeued, or its solver stopped (waits up to `wait_s` for it to stop), or
  // its files deleted. Returns the status before, nullopt for an unknown job.
  std::optional<JobStatus> dismiss(const std::string& id, double wait_s = 5.0);

  // Where a finished job's files live.
  std::filesystem::path job_directory(const std::string& id) const;
  PoolStatistics statistics() const;

 private:
  enum class StopReason { none, dismissed, timeout, shutdown };
  struct RunningJob;

  void work();
  void watch_deadlines();
  void execute(const JobRecord& job, RunningJob& running);
  void publish(const std::filesystem::path& partial, const JobRecord& job,
               const std::vector<Warning>& warnings);
  void settle_stopped(const JobRecord& job, StopReason reason, const std::string& detail);
  // Runs a store write until it succeeds: the store busy (another process holding the lock past
  // the busy timeout) is logged and retried with back-off, 0.5 s doubling to 30 s, any other
  // error five times. Returns false, the write not done, when the pool stops first or the error
  // persists: the job is then still `running` in the store, and the next start-up's recovery
  // takes it back.
  bool until_stored(const JobRecord& job, const char* what, const std::function<void()>& write);
  static void request_stop(RunningJob& running, StopReason reason);

  JobStore& store_;
  JobRunner runner_;
  PoolOptions options_;

  mutable std::mutex mutex_;
  std::condition_variable wake_;      // work queued, or stopping
  std::condition_variable finished_;  // a running job ended
  std::condition_variable watchdog_;  // stopping, for the deadline watchdog
  std::condition_variable retry_;     // stopping, for a store write waiting to be retried
  bool stopping_ = false;
  bool work_queued_ = false;  // a submission since a worker last looked: ends an idle wait
  std::map<std::string, std::shared_ptr<RunningJob>> running_;
  std::vector<std::thread> threads_;
  std::atomic<std::int64_t> steps_total_{0};
};

}  // namespace slopesph::service
