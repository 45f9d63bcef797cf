// The service's structured log: one JSON object per line on stderr for each request and each job
// transition ({"time": ..., "event": ..., "job": ..., ...}), so that a log shipper or `jq` can
// read it; each job's own lines also go to DATA/logs/ID.jsonl, served at GET /jobs/{id}/log.
#pragma once

#include <cstdio>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

namespace slopesph::service {

class EventLog {
 public:
  // `job_logs`: the directory of the per-job files (created when missing).
  explicit EventLog(std::filesystem::path job_logs, std::FILE* stream = stderr);

  // A line on the stream only. `fields` is an object; "time" and "event" come first.
  void service(const std::string& event, const nlohmann::ordered_json& fields = {});
  // A line on the stream and in the job's own log, with "job" after "event".
  void job(const std::string& job_id, const std::string& event,
           const nlohmann::ordered_json& fields = {});

  std::filesystem::path job_log_path(const std::string& job_id) const;

 private:
  static std::string line(const std::string& event, const std::string& job_id,
                          const nlohmann::ordered_json& fields);
  void write_stream(const std::string& text);

  std::filesystem::path job_logs_;
  int stream_fd_;
};

// UTC now as RFC 3339 with milliseconds, e.g. 2026-12-17T22:50:01.123Z.
std::string utc_timestamp_ms();

}  // namespace slopesph::service
