#include "server/service/job_query_params.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <regex>
#include <string_view>

#include "server/service/problem.h"
#include "server/service/status_document.h"

namespace slopesph::service {
namespace {

[[noreturn]] void reject(const std::string& detail) {
  throw ProblemError({400, problem_type("invalid-parameter"), "Invalid query parameter", detail});
}

std::string percent_encode(const std::string& text) {
  std::string encoded;
  for (const unsigned char c : text) {
    if (std::isalnum(c) || c == '-' || c == '_' || c == '.' || c == '~' || c == ':') {
      encoded += static_cast<char>(c);
    } else {
      char escape[4];
      std::snprintf(escape, sizeof escape, "%%%02X", c);
      encoded += escape;
    }
  }
  return encoded;
}

// OGC array parameters come comma-separated (status=running,successful) or repeated.
std::vector<std::string> list_items(const std::string& value) {
  std::vector<std::string> items;
  std::size_t start = 0;
  for (std::size_t comma; (comma = value.find(',', start)) != std::string::npos;
       start = comma + 1) {
    items.push_back(value.substr(start, comma - start));
  }
  items.push_back(value.substr(start));
  return items;
}

double seconds_value(const std::string& name, const std::string& value) {
  char* end = nullptr;
  const double seconds = std::strtod(value.c_str(), &end);
  if (value.empty() || *end != '\0' || !(seconds >= 0.0) || seconds > 1e12) {
    reject(name + " must be a number of seconds >= 0, not '" + value.substr(0, 40) + "'");
  }
  return seconds;
}

// datetime: an instant, or an interval "START/END" whose open ends are ".." or empty (OGC API -
// Common); a job matches by its creation time.
void read_datetime(const std::string& value, JobQuery& query) {
  const std::string hint =
      "datetime must be an RFC 3339 date-time or an interval START/END "
      "(an open end is ..), e.g. 2026-12-17T00:00:00Z/..";
  const auto slash = value.find('/');
  const auto bound = [&](const std::string& text) -> std::optional<std::string> {
    if (slash != std::string::npos && (text.empty() || text == "..")) return std::nullopt;
    const std::optional<std::string> instant = utc_instant(text);
    if (!instant) reject(hint);
    return instant;
  };
  if (slash == std::string::npos) {
    query.created_from = query.created_to = bound(value);
    return;
  }
  if (value.find('/', slash + 1) != std::string::npos) reject(hint);
  query.created_from = bound(value.substr(0, slash));
  query.created_to = bound(value.substr(slash + 1));
}

void read_limit(const std::string& value, JobQuery& query) {
  char* end = nullptr;
  const long limit = std::strtol(value.c_str(), &end, 10);
  if (value.empty() || *end != '\0' || limit < 1 || limit > kMaxPageSize) {
    reject("limit must be an integer in [1, " + std::to_string(kMaxPageSize) + "]");
  }
  query.limit = static_cast<int>(limit);
}

void read_cursor(const std::string& value, JobQuery& query) {
  char* end = nullptr;
  const long long cursor = std::strtoll(value.c_str(), &end, 10);
  if (value.empty() || *end != '\0' || cursor < 1) reject("cursor is not one we sent");
  query.before_sequence = cursor;
}

void read_tag(const std::string& value, JobQuery& query) {
  const auto colon = value.find(':');
  if (value.empty() || colon == 0) reject("tag must be KEY or KEY:VALUE");
  if (colon == std::string::npos) {
    query.tags.emplace_back(value, std::nullopt);
  } else {
    query.tags.emplace_back(value.substr(0, colon), value.substr(colon + 1));
  }
}

// One filter parameter; false if `name` is not one.
bool read_filter(const std::string& name, const std::string& value, JobQuery& query) {
  if (name == "status") {
    for (const std::string& item : list_items(value)) {
      const auto status = parse_status(item);
      if (!status) reject("status must be accepted|running|successful|failed|dismissed");
      query.statuses.push_back(*status);
    }
  } else if (name == "processID") {
    bool ours = false;
    for (const std::string& item : list_items(value)) ours = ours || item == kProcessId;
    query.no_process_matches = query.no_process_matches || !ours;
  } else if (name == "tag") {
    read_tag(value, query);
  } else if (name == "sweep") {
    if (value.empty()) reject("sweep must be a sweep's id");
    query.sweep_id = value;
  } else if (name == "datetime") {
    read_datetime(value, query);
  } else if (name == "minDuration") {
    query.min_duration_s = seconds_value(name, value);
  } else if (name == "maxDuration") {
    query.max_duration_s = seconds_value(name, value);
  } else {
    return false;
  }
  return true;
}

}  // namespace

std::optional<std::string> utc_instant(const std::string& text) {
  static const std::regex pattern(
      R"((\d{4})-(\d\d)-(\d\d)[Tt](\d\d):(\d\d):(\d\d)(\.\d+)?([Zz]|([+-])(\d\d):(\d\d)))");
  std::smatch part;
  if (!std::regex_match(text, part, pattern)) return std::nullopt;
  const auto number = [&](int i) { return std::stoi(part[i].str()); };
  std::tm fields{};
  fields.tm_year = number(1) - 1900;
  fields.tm_mon = number(2) - 1;
  fields.tm_mday = number(3);
  fields.tm_hour = number(4);
  fields.tm_min = number(5);
  fields.tm_sec = number(6);
  if (fields.tm_mon > 11 || fields.tm_mday < 1 || fields.tm_mday > 31 || fields.tm_hour > 23 ||
      fields.tm_min > 59 || fields.tm_sec > 60) {
    return std::nullopt;
  }
  std::time_t seconds = timegm(&fields);
  if (part[9].matched) {
    const int offset = (number(10) * 60 + number(11)) * 60;
    seconds += part[9].str() == "+" ? -offset : offset;
  }
  const int millis =
      part[7].matched ? static_cast<int>(std::stod("0" + part[7].str()) * 1000.0) : 0;
  std::tm utc{};
  gmtime_r(&seconds, &utc);
  char formatted[96];  // room for any int the compiler cannot rule out
  std::snprintf(formatted, sizeof formatted, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ",
                utc.tm_year + 1900, utc.tm_mon + 1, utc.tm_mday, utc.tm_hour, utc.tm_min,
                utc.tm_sec, std::min(millis, 999));
  return formatted;
}

void read_job_query(const std::multimap<std::string, std::string>& params, JobQuery& query,
                    std::string& echo) {
  for (const auto& [name, value] : params) {
    if (name == "limit") {
      read_limit(value, query);
    } else if (name == "cursor") {
      read_cursor(value, query);
    } else if (name == "f") {
      if (value != "json") reject("f must be json: the job list has no other form");
    } else if (read_filter(name, value, query)) {
      echo += "&" + name + "=" + percent_encode(value);
    } else {
      reject("unknown parameter '" + name.substr(0, 40) +
             "'; the job list takes status, processID, datetime, minDuration, maxDuration, tag, "
             "sweep, limit, cursor and f");
    }
  }
}

}  // namespace slopesph::service
