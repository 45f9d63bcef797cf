#include "server/service/event_log.h"

#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <cerrno>
#include <ctime>

namespace slopesph::service {

std::string utc_timestamp_ms() {
  const auto now = std::chrono::system_clock::now();
  const std::time_t seconds = std::chrono::system_clock::to_time_t(now);
  const auto millis =
      std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
  std::tm utc{};
  gmtime_r(&seconds, &utc);
  char text[32];
  const std::size_t length = std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%S", &utc);
  std::snprintf(text + length, sizeof text - length, ".%03dZ", static_cast<int>(millis));
  return text;
}

EventLog::EventLog(std::filesystem::path job_logs, std::FILE* stream)
    : job_logs_(std::move(job_logs)), stream_fd_(::fileno(stream)) {
  std::fflush(stream);  // what went through the FILE before comes first
  std::filesystem::create_directories(job_logs_);
}

std::string EventLog::line(const std::string& event, const std::string& job_id,
                           const nlohmann::ordered_json& fields) {
  nlohmann::ordered_json entry = {{"time", utc_timestamp_ms()}, {"event", event}};
  if (!job_id.empty()) entry["job"] = job_id;
  if (fields.is_object()) {
    for (const auto& [name, value] : fields.items()) entry[name] = value;
  }
  // Request paths and error texts may carry a client's ill-formed UTF-8: replaced, not thrown.
  return entry.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

void EventLog::write_stream(const std::string& text) {
  // One write(2) per line, no lock: on a pipe a write of up to PIPE_BUF (4 KiB) bytes is never
  // interleaved with another, on a file opened for appending neither, and a longer line (a long
  // error detail) is rare. A lock here was one more queue for 200 serving threads.
  for (std::size_t written = 0; written < text.size();) {
    const ssize_t count = ::write(stream_fd_, text.data() + written, text.size() - written);
    if (count < 0 && errno == EINTR) continue;
    if (count <= 0) return;  // a log line lost must not fail the request
    written += static_cast<std::size_t>(count);
  }
}

void EventLog::service(const std::string& event, const nlohmann::ordered_json& fields) {
  write_stream(line(event, "", fields));
}

void EventLog::job(const std::string& job_id, const std::string& event,
                   const nlohmann::ordered_json& fields) {
  const std::string text = line(event, job_id, fields);
  write_stream(text);
  // O_APPEND: each line lands whole at the end even when a worker and a request write at once.
  const int file =
      ::open(job_log_path(job_id).c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (file < 0) return;  // a log line lost must not fail the job
  [[maybe_unused]] const ssize_t written = ::write(file, text.data(), text.size());
  ::close(file);
}

std::filesystem::path EventLog::job_log_path(const std::string& job_id) const {
  return job_logs_ / (job_id + ".jsonl");
}

}  // namespace slopesph::service
