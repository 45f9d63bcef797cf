// GET /jobs query parameters (OGC API - Processes job list, and ours) read into a JobQuery.
#pragma once

#include <map>
#include <optional>
#include <string>

#include "server/service/job_store.h"

namespace slopesph::service {

inline constexpr int kDefaultPageSize = 50;
inline constexpr int kMaxPageSize = 1000;

// Reads every parameter into `query`; `echo` gets the filters as "&name=value..." for the page
// links. A parameter it does not know, or a value it cannot read, is a 400 problem
// (ProblemError): a filter silently ignored would list jobs the client did not ask for.
void read_job_query(const std::multimap<std::string, std::string>& params, JobQuery& query,
                    std::string& echo);

// An RFC 3339 date-time ("2026-12-17T10:00:00Z", fractions and +hh:mm offsets allowed) in the
// store's form, UTC with milliseconds; nullopt if it is not one.
std::optional<std::string> utc_instant(const std::string& text);

}  // namespace slopesph::service
