// The options of `slopesph serve`, parsed and range-checked in one place.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace slopesph::service {

struct ServeOptions {
  std::string host = "127.0.0.1";
  int port = 8080;  // 0: any free port (printed on start-up)
  std::filesystem::path data_dir = "data";
  int workers = 1;
  // Whether --workers was given: with the Slurm executor it then bounds the jobs in Slurm at once,
  // and without it nothing does (Slurm queues them).
  bool workers_given = false;
  int threads_per_job = 1;
  int max_queued = 100;
  std::size_t max_sweep_members = 500;
  // POST /analyses/limit-equilibrium: the most slices its searches may cut (ServiceConfig).
  long max_analysis_slices = 20'000'000;
  int max_concurrent_analyses = 2;
  std::optional<std::filesystem::path> token_file;
  bool insecure = false;        // allow a non-loopback address without tokens
  bool public_metrics = false;  // /metrics without a token even with --token-file
  double job_timeout_s = 3600;  // wall-time limit of one run; 0: none
  double checkpoint_interval_s = 300;  // wall time between a run's checkpoints; 0: on stop only
  int max_attempts = 3;         // runs interrupted by a crash before a job fails
  // Each keep-alive connection holds one for its life (cpp-httplib 0.11.4), and a screening
  // campaign's pollers are hundreds of connections: with 16, 200 pollers got 99 % 503 `busy`,
  // with 256 none (docs/service.md). Idle ones sleep in the read, and the keep-alive timeout
  // bounds how long.
  int http_threads = 256;
  std::size_t max_request_bytes = 8u << 20;
  // Callbacks (callback_sender.h): retried for this long after the event, the first retry after
  // callback_backoff_s and doubling, each attempt's socket timeouts callback_timeout_s.
  double callback_retry_s = 600;
  double callback_backoff_s = 1;
  double callback_timeout_s = 5;
  // Who runs the jobs: "local" (the worker threads) or "slurm" (one sbatch each, docs/cluster.md).
  std::string executor = "local";
  std::string slurm_partition, slurm_account, slurm_time_limit, slurm_extra;
  double slurm_poll_s = 2;
  std::string slurm_slopesph;  // slopesph's path on the compute nodes; "": this one's
};

// HOST:PORT as the authority of a URL: an IPv6 address in brackets ("[::1]:8080", RFC 3986
// section 3.2.2), the form --listen takes and the start-up line prints.
std::string host_and_port(const std::string& host, int port);

// Adds the options of `slopesph serve` to `serve` (also the test servers' parser), which parses
// them into `options`.
void add_serve_options(CLI::App& serve, ServeOptions& options);

}  // namespace slopesph::service
