// The options of `slopesph serve`, parsed and range-checked in one place.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

#include "server/commands.h"

namespace slopesph::service {

struct ServeOptions {
  std::string host = "127.0.0.1";
  int port = 8080;  // 0: any free port (printed on start-up)
  std::filesystem::path data_dir = "data";
  int workers = 1;
  int threads_per_job = 1;
  int max_queued = 100;
  std::optional<std::filesystem::path> token_file;
  bool insecure = false;        // allow a non-loopback address without tokens
  bool public_metrics = false;  // /metrics without a token even with --token-file
  double job_timeout_s = 3600;  // wall-time limit of one run; 0: none
  int max_attempts = 3;         // runs interrupted by a crash before a job fails
  int http_threads = 16;
  std::size_t max_request_bytes = 8u << 20;
  bool help = false;
};

// Throws std::invalid_argument naming the option at fault.
ServeOptions parse_serve_options(const cli::Arguments& args);
extern const char* const kServeUsage;

}  // namespace slopesph::service
