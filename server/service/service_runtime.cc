#include "server/service/service_runtime.h"

#include "server/service/callback_sender.h"
#include "server/service/data_dir_lock.h"
#include "server/service/http_server.h"
#include "server/service/slurm_commands.h"
#include "server/service/slurm_executor.h"
#include "server/service/worker_pool.h"

#include <pthread.h>
#include <signal.h>

#include <atomic>
#include <memory>
#include <chrono>
#include <cstdio>
#include <stdexcept>
#include <thread>

namespace slopesph::service {
namespace {

// Signals go to one thread that waits for them, so no handler runs inside a solver or SQLite.
sigset_t block_stop_signals() {
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGTERM);
  sigaddset(&signals, SIGINT);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  return signals;
}

void refuse_open_bind(const ServeOptions& options) {
  if (is_loopback_host(options.host) || options.token_file || options.insecure) return;
  throw std::invalid_argument("refusing to listen on " + options.host +
                              " without --token-file: anyone on the network could submit jobs "
                              "(add --insecure to do it anyway)");
}

PoolOptions pool_options(const ServeOptions& options) {
  return {.workers = options.workers,
          .threads_per_job = options.threads_per_job,
          .job_timeout_s = options.job_timeout_s,
          .progress_write_interval_s = 1.0,
          .checkpoint_interval_s = options.checkpoint_interval_s};
}

CallbackOptions callback_options(const ServeOptions& options) {
  CallbackOptions callbacks;
  callbacks.retry_s = options.callback_retry_s;
  callbacks.first_backoff_s = options.callback_backoff_s;
  callbacks.timeout_s = options.callback_timeout_s;
  return callbacks;
}

ServiceConfig service_config(const ServeOptions& options) {
  ServiceConfig config;
  config.data_dir = options.data_dir;
  config.max_queued = options.max_queued;
  config.max_sweep_members = options.max_sweep_members;
  config.max_request_bytes = options.max_request_bytes;
  config.max_analysis_slices = options.max_analysis_slices;
  config.max_concurrent_analyses = options.max_concurrent_analyses;
  config.public_metrics = options.public_metrics;
  return config;
}

std::unique_ptr<Executor> make_executor(const ServeOptions& options, JobStore& store,
                                        ResultStore& results, EventLog& events, JobRunner runner) {
  if (options.executor != "slurm") {
    return std::make_unique<WorkerPool>(store, results, events, std::move(runner),
                                        pool_options(options));
  }
  SlurmOptions slurm{.partition = options.slurm_partition,
                     .account = options.slurm_account,
                     .time_limit = options.slurm_time_limit,
                     .extra = slurm::split_words(options.slurm_extra),
                     .poll_s = options.slurm_poll_s,
                     .slopesph = options.slurm_slopesph,
                     .threads_per_job = options.threads_per_job,
                     .max_in_slurm = options.workers_given ? options.workers : 0,
                     .checkpoint_interval_s = options.checkpoint_interval_s};
  return std::make_unique<SlurmExecutor>(store, results, events, options.data_dir,
                                         std::move(slurm));
}

// After start-up recovery, before the workers: only a successful job keeps its files, and a
// queued one what its last run left (a checkpoint to resume from), and so does one still
// running in Slurm (the Slurm executor's; for the local workers nothing runs after recovery).
void sweep_results(const ResultStore& results, const JobStore& store) {
  const auto has_status = [&store](JobStatus status) {
    return [&store, status](const std::string& id) {
      const auto job = store.find(id, std::nullopt);
      return job && job->status == status;
    };
  };
  const auto queued = has_status(JobStatus::accepted);
  const auto running = has_status(JobStatus::running);
  results.sweep(has_status(JobStatus::successful),
                [&](const std::string& id) { return queued(id) || running(id); });
}

// The HTTP server's thread, stopped and joined however run_service is left: an exception from
// start-up recovery (the store locked by another process, say) would otherwise destroy a joinable
// thread, which ends the process with std::terminate instead of an error message.
class ServingThread {
 public:
  explicit ServingThread(HttpServer& http)
      : http_(http), thread_([this] {
          http_.serve();
          returned_ = true;
        }) {}
  ~ServingThread() { stop(); }
  ServingThread(const ServingThread&) = delete;
  ServingThread& operator=(const ServingThread&) = delete;
  void stop() {
    if (!thread_.joinable()) return;
    // A stop() before the thread listens is lost (the library ignores it): repeat it until
    // serve() has returned, then join.
    while (!returned_) {
      http_.stop();
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    thread_.join();
  }

 private:
  HttpServer& http_;
  std::atomic<bool> returned_{false};  // serve() is over
  std::thread thread_;                 // last: it starts in the constructor and reads the above
};

}  // namespace

int run_service(const ServeOptions& options, ScenarioContract contract, JobRunner runner) {
  refuse_open_bind(options);
  const sigset_t stop_signals = block_stop_signals();  // before any thread starts
  std::filesystem::create_directories(options.data_dir);
  const DataDirLock only_service(options.data_dir);  // before the store recovers any job
  JobStore store(options.data_dir / "jobs.sqlite3");
  // In Slurm's queue, a job submitted waits as one held back does: both count against
  // --max-queued.
  store.count_running_as_waiting(options.executor == "slurm");
  EventLog events(options.data_dir / "logs");
  ResultStore results(options.data_dir / "jobs");
  const std::unique_ptr<Executor> executor =
      make_executor(options, store, results, events, std::move(runner));
  Executor& pool = *executor;
  CallbackSender callbacks(store, events, callback_options(options));
  ServiceContext context{
      .config = service_config(options),
      .contract = std::move(contract),
      .store = store,
      .results = results,
      .pool = pool,
      .log = events,
      .tokens = options.token_file ? TokenTable::load(*options.token_file) : TokenTable{},
      .requests = {},
      .workers = options.executor != "slurm" ? options.workers
                 : options.workers_given      ? options.workers
                                              : 0};
  HttpServer http(context, {.threads = options.http_threads});
  const int port = http.bind(options.host, options.port);
  if (port < 0)
    throw std::runtime_error("cannot listen on " + host_and_port(options.host, options.port));
  ServingThread serving(http);
  std::printf("listening on http://%s\n", host_and_port(options.host, port).c_str());
  std::fflush(stdout);

  const auto recovered = pool.recover(store, options.max_attempts);
  if (recovered.requeued + recovered.failed > 0) {
    events.service("recovered", {{"requeued", recovered.requeued}, {"failed", recovered.failed}});
  }
  sweep_results(results, store);
  pool.start();
  callbacks.start();  // with the deliveries a stop or a crash left pending
  context.ready = true;

  int received = 0;
  sigwait(&stop_signals, &received);
  events.service("stopping", {{"signal", received == SIGTERM ? "SIGTERM" : "SIGINT"}});
  context.ready = false;
  serving.stop();  // no new requests
  pool.stop();     // running solvers stop; their jobs wait in the queue for the next start
  // After the workers' last transitions; what is still pending waits in the store.
  callbacks.stop();
  return 0;
}

}  // namespace slopesph::service
