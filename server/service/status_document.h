// JSON documents describing jobs: the OGC statusInfo (with our own fields) and the job list.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "server/service/job_store.h"

namespace slopesph::service {

inline constexpr const char* kProcessId = "slope-sph";

// Progress 0-100 from simulated time over total time; 100 once successful.
int progress_percent(const JobRecord& job);

// Every href starts with `link_base` (http_routes.h).
nlohmann::json status_document(const JobRecord& job, const std::string& link_base);

// `self_path` and `next_path` ("" on the last page) follow `link_base`.
nlohmann::json job_list_document(const JobPage& page, const std::string& link_base,
                                 const std::string& self_path, const std::string& next_path);

nlohmann::json link(const std::string& href, const std::string& rel, const std::string& type,
                    const std::string& title = "");

}  // namespace slopesph::service
