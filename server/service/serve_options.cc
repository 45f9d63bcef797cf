#include "server/service/serve_options.h"

#include <charconv>
#include <string>

#include "server/command_line.h"

namespace slopesph::service {

namespace {

// HOST:PORT, with [v6-address]:PORT for IPv6.
void set_listen_address(const std::string& text, ServeOptions& options) {
  const auto colon = text.rfind(':');
  int port = -1;
  if (colon != std::string::npos && colon != 0) {
    const char* end = text.data() + text.size();
    const auto [stop, status] = std::from_chars(text.data() + colon + 1, end, port);
    if (status != std::errc() || stop != end) port = -1;
  }
  if (port < 0 || port > 65535) {
    throw CLI::ValidationError("--listen",
                               "needs HOST:PORT with PORT in [0, 65535], got '" + text + "'");
  }
  std::string host = text.substr(0, colon);
  if (host.size() > 2 && host.front() == '[' && host.back() == ']') {
    host = host.substr(1, host.size() - 2);
  } else if (host.find(':') != std::string::npos) {
    // "::1:8080" reads as the address ::1:8080 as well as ::1 with a port.
    throw CLI::ValidationError("--listen", "an IPv6 address goes in brackets: [" + host +
                                               "]:" + text.substr(colon + 1) + ", got '" + text +
                                               "'");
  }
  options.host = host;
  options.port = port;
}

void add_network_options(CLI::App& serve, ServeOptions& options) {
  serve
      .add_option_function<std::string>(
          "--listen", [&options](const std::string& text) { set_listen_address(text, options); },
          "the address to serve on; PORT 0 picks a free one, printed as 'listening on "
          "http://HOST:PORT'")
      ->type_name("HOST:PORT")
      ->default_str(host_and_port(options.host, options.port));
  serve
      .add_option_function<std::string>(
          "--token-file", [&options](const std::string& path) { options.token_file = path; },
          "the tenants' bearer tokens, one 'NAME TOKEN' a line (default: none)")
      ->check(CLI::ExistingFile);
  serve.add_flag("--insecure", options.insecure, "allow a non-loopback HOST without --token-file");
  serve.add_flag("--public-metrics", options.public_metrics,
                 "/metrics (every tenant's job counts) without a token even with --token-file");
  serve.add_option("--http-threads", options.http_threads, "HTTP threads, one per open connection")
      ->check(CLI::Range(2, 1024))
      ->capture_default_str();
  serve.add_option("--max-request-bytes", options.max_request_bytes, "the largest request body")
      ->check(CLI::Range(std::size_t{1024}, std::size_t{1} << 30))
      ->capture_default_str();
}

void add_job_options(CLI::App& serve, ServeOptions& options) {
  serve.add_option("--data", options.data_dir, "the folder of the job store and result files")
      ->type_name("DIR")
      ->default_str(options.data_dir.string());
  serve
      .add_option("--workers", options.workers,
                  "jobs run at the same time; with --executor slurm, the most jobs in Slurm at "
                  "once (default: no limit)")
      ->check(CLI::Range(1, 256))
      ->each([&options](const std::string&) { options.workers_given = true; })
      ->capture_default_str();
  serve.add_option("--threads-per-job", options.threads_per_job, "solver threads of each job")
      ->check(CLI::Range(1, 1024))
      ->capture_default_str();
  serve.add_option("--max-analysis-slices", options.max_analysis_slices,
                   "the most slices one POST /analyses/limit-equilibrium may cut, its work in the "
                   "request thread (0.2-0.45 us each: 20 million, 4-9 s of one core)")
      ->check(CLI::Range(1L, 1'000'000'000'000L))
      ->capture_default_str();
  serve.add_option("--max-concurrent-analyses", options.max_concurrent_analyses,
                   "POST /analyses/limit-equilibrium requests answered at once; past it 503 busy")
      ->check(CLI::Range(1, 1024))
      ->capture_default_str();
  serve.add_option("--max-queued", options.max_queued,
                   "queued jobs before a submission gets 503; with --executor slurm, the jobs "
                   "queued or in Slurm")
      ->check(CLI::Range(0, 1'000'000))
      ->capture_default_str();
  serve
      .add_option("--max-sweep-members", options.max_sweep_members,
                  "jobs one sweep may make (POST /sweeps is 422 beyond)")
      ->check(CLI::Range(1, 100'000))
      ->capture_default_str();
  serve.add_option("--job-timeout-s", options.job_timeout_s, "wall-time limit of one run; 0: none")
      ->check(cli::kNonNegative)
      ->capture_default_str();
  serve
      .add_option("--checkpoint-interval-s", options.checkpoint_interval_s,
                  "wall time between a running job's checkpoints, which a restarted job resumes "
                  "from; 0: only when the service stops")
      ->check(cli::kNonNegative)
      ->capture_default_str();
  serve
      .add_option("--max-attempts", options.max_attempts,
                  "runs interrupted by a crash before a job fails")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
}

void add_callback_options(CLI::App& serve, ServeOptions& options) {
  serve
      .add_option("--callback-retry-s", options.callback_retry_s,
                  "how long a callback that fails is retried before it is given up")
      ->check(CLI::Range(0.0, 7.0 * 86400.0))
      ->capture_default_str();
  serve
      .add_option("--callback-backoff-s", options.callback_backoff_s,
                  "the wait before a failed callback's first retry, doubling to 60 s")
      ->check(CLI::Range(0.01, 60.0))
      ->capture_default_str();
  serve
      .add_option("--callback-timeout-s", options.callback_timeout_s,
                  "connect, read and write timeout of one callback attempt")
      ->check(CLI::Range(0.1, 300.0))
      ->capture_default_str();
}

void add_slurm_options(CLI::App& serve, ServeOptions& options) {
  serve.add_option("--executor", options.executor, "who runs the jobs: this host's workers or Slurm")
      ->check(CLI::IsMember({"local", "slurm"}))
      ->capture_default_str();
  serve.add_option("--slurm-partition", options.slurm_partition, "sbatch --partition")
      ->type_name("P");
  serve.add_option("--slurm-account", options.slurm_account, "sbatch --account")->type_name("A");
  serve.add_option("--slurm-time-limit", options.slurm_time_limit,
                   "sbatch --time of each job (default: the partition's)")
      ->type_name("T");
  serve.add_option("--slurm-extra", options.slurm_extra,
                   "further sbatch options, e.g. '--mem=8G --qos=long'")
      ->type_name("'OPTIONS'");
  serve.add_option("--slurm-poll-s", options.slurm_poll_s, "seconds between squeue calls")
      ->check(CLI::Range(0.1, 600.0))
      ->capture_default_str();
  serve.add_option("--slurm-slopesph", options.slurm_slopesph,
                   "slopesph's path on the compute nodes (default: this executable's)")
      ->type_name("PATH");
}

}  // namespace

std::string host_and_port(const std::string& host, int port) {
  const bool ipv6 = host.find(':') != std::string::npos;
  return (ipv6 ? "[" + host + "]" : host) + ":" + std::to_string(port);
}

void add_serve_options(CLI::App& serve, ServeOptions& options) {
  add_network_options(serve, options);
  add_job_options(serve, options);
  add_callback_options(serve, options);
  add_slurm_options(serve, options);
  serve.footer(
      "A non-loopback HOST needs --token-file (or --insecure). With --token-file, /metrics "
      "needs a token too, unless --public-metrics.");
}

}  // namespace slopesph::service
