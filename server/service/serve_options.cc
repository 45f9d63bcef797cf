#include "server/service/serve_options.h"
#include "server/option_values.h"

#include <stdexcept>

namespace slopesph::service {

const char* const kServeUsage =
    "usage: slopesph serve [--listen HOST:PORT] [--data DIR] [--workers N] [--threads-per-job T]\n"
    "                      [--max-queued Q] [--token-file F] [--insecure] [--job-timeout-s S]\n"
    "                      [--max-attempts A] [--http-threads H] [--max-request-bytes B]\n"
    "                      [--public-metrics]\n"
    "  Serves OGC API - Processes jobs over HTTP. Defaults: 127.0.0.1:8080, ./data, 1 worker,\n"
    "  1 thread per job, 100 queued jobs, no tokens, 3600 s per run, 3 attempts, 256 HTTP\n"
    "  threads (one per open connection).\n"
    "  PORT 0 picks a free port; the address is printed as 'listening on http://HOST:PORT'.\n"
    "  A non-loopback HOST needs --token-file (or --insecure). With --token-file, /metrics\n"
    "  (every tenant's job counts) needs a token too, unless --public-metrics.\n";

namespace {

double parse_seconds(const std::string& option, const std::string& text) {
  std::size_t used = 0;
  double value = -1;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !(value >= 0.0)) {
    throw std::invalid_argument(option + " needs a number of seconds >= 0, got '" + text + "'");
  }
  return value;
}

// HOST:PORT, with [v6-address]:PORT for IPv6.
void parse_listen(const std::string& text, ServeOptions& options) {
  const auto colon = text.rfind(':');
  if (colon == std::string::npos || colon == 0) {
    throw std::invalid_argument("--listen needs HOST:PORT, got '" + text + "'");
  }
  std::string host = text.substr(0, colon);
  if (host.size() > 2 && host.front() == '[' && host.back() == ']') {
    host = host.substr(1, host.size() - 2);
  }
  options.host = host;
  options.port =
      static_cast<int>(cli::integer_option("--listen", text.substr(colon + 1), 0, 65535));
}

}  // namespace

ServeOptions parse_serve_options(const cli::Arguments& args) {
  ServeOptions options;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& option = args[i];
    if (option == "--help" || option == "-h") {
      options.help = true;
      continue;
    }
    if (option == "--public-metrics") {
      options.public_metrics = true;
      continue;
    }
    if (option == "--insecure") {
      options.insecure = true;
      continue;
    }
    if (i + 1 >= args.size()) throw std::invalid_argument(option + ": unknown option or no value");
    const std::string& value = args[++i];
    if (option == "--listen") {
      parse_listen(value, options);
    } else if (option == "--data") {
      options.data_dir = value;
    } else if (option == "--workers") {
      options.workers = static_cast<int>(cli::integer_option(option, value, 1, 256));
    } else if (option == "--threads-per-job") {
      options.threads_per_job = static_cast<int>(cli::integer_option(option, value, 1, 1024));
    } else if (option == "--max-queued") {
      options.max_queued = static_cast<int>(cli::integer_option(option, value, 0, 1'000'000));
    } else if (option == "--token-file") {
      options.token_file = value;
    } else if (option == "--job-timeout-s") {
      options.job_timeout_s = parse_seconds(option, value);
    } else if (option == "--max-attempts") {
      options.max_attempts = static_cast<int>(cli::integer_option(option, value, 1, 100));
    } else if (option == "--http-threads") {
      options.http_threads = static_cast<int>(cli::integer_option(option, value, 2, 1024));
    } else if (option == "--max-request-bytes") {
      options.max_request_bytes =
          static_cast<std::size_t>(cli::integer_option(option, value, 1024, 1L << 30));
    } else {
      throw std::invalid_argument("unknown option " + option);
    }
  }
  return options;
}

}  // namespace slopesph::service
