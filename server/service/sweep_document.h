// JSON documents describing sweeps: one sweep with its members and their counts by status, and
// the list of sweeps.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "server/service/job_store.h"

namespace slopesph::service {

// The sweep's status: accepted until a member starts; running while any member waits or runs;
// then failed when any member failed, else dismissed when any was dismissed, else successful.
JobStatus sweep_status(const std::vector<JobRecord>& members);

// Every href starts with `link_base` (http_routes.h).
nlohmann::json sweep_document(const SweepRecord& sweep, const std::vector<JobRecord>& members,
                              const std::string& link_base);

// The sweeps (without their members), newest first.
nlohmann::json sweep_list_document(const SweepPage& page, const std::string& link_base);

}  // namespace slopesph::service
