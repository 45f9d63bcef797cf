#include "server/service/sweep_document.h"

#include <algorithm>
#include <map>

#include "server/service/status_document.h"

namespace slopesph::service {
namespace {

// {pointer: [values]} from the stored [{"pointer", "values"}] (kept as a list to keep the order).
nlohmann::json vary_object(const nlohmann::json& varied) {
  nlohmann::json vary = nlohmann::json::object();
  for (const nlohmann::json& field : varied) {
    if (field.contains("pointer")) vary[field["pointer"].get<std::string>()] = field.value("values", nlohmann::json::array());
  }
  return vary;
}

nlohmann::json brief(const SweepRecord& sweep, const std::string& link_base) {
  const std::string self = link_base + "/sweeps/" + sweep.id;
  nlohmann::json document = {{"sweepID", sweep.id},
                             {"name", sweep.name},
                             {"created", sweep.created},
                             {"combine", sweep.combine},
                             {"vary", vary_object(sweep.varied)},
                             {"tags", sweep.tags},
                             {"numberOfMembers", sweep.member_count}};
  document["links"] = {
      link(self, "self", "application/json", "this sweep"),
      link(self + "/summary", "describedby", "application/json", "one row per member (JSON)"),
      link(self + "/summary.csv", "alternate", "text/csv", "one row per member (CSV)"),
      link(link_base + "/jobs?sweep=" + sweep.id, "item", "application/json", "its member jobs")};
  return document;
}

nlohmann::json member_entry(const JobRecord& job, const std::string& link_base) {
  nlohmann::json warnings = nlohmann::json::array();
  for (const Warning& warning : job.warnings) warnings.push_back(warning.code);
  nlohmann::json entry = {{"member", job.sweep ? job.sweep->index : 0},
                          {"jobID", job.id},
                          {"status", status_name(job.status)},
                          {"progress", progress_percent(job)},
                          {"varied", job.sweep ? job.sweep->varied : nlohmann::json::object()},
                          {"warnings", warnings}};
  if (job.failure) entry["failure"] = {{"reason", reason_name(job.failure->reason)}};
  entry["links"] = {link(link_base + "/jobs/" + job.id, "status", "application/json",
                         "the member's status")};
  return entry;
}

}  // namespace

JobStatus sweep_status(const std::vector<JobRecord>& members) {
  std::map<JobStatus, int> count;
  for (const JobRecord& job : members) ++count[job.status];
  const int total = static_cast<int>(members.size());
  if (count[JobStatus::accepted] == total) return JobStatus::accepted;
  if (count[JobStatus::accepted] + count[JobStatus::running] > 0) return JobStatus::running;
  if (count[JobStatus::failed] > 0) return JobStatus::failed;
  if (count[JobStatus::dismissed] > 0) return JobStatus::dismissed;
  return JobStatus::successful;
}

nlohmann::json sweep_document(const SweepRecord& sweep, const std::vector<JobRecord>& members,
                              const std::string& link_base) {
  nlohmann::json document = brief(sweep, link_base);
  nlohmann::json counts = nlohmann::json::object();
  for (const JobStatus status : kAllStatuses) counts[status_name(status)] = 0;
  nlohmann::json entries = nlohmann::json::array();
  long percent_sum = 0;
  for (const JobRecord& job : members) {
    counts[status_name(job.status)] = counts[status_name(job.status)].get<int>() + 1;
    // A member that has ended, however, is done: the sweep's progress is its share of the work.
    const bool ended = job.status != JobStatus::accepted && job.status != JobStatus::running;
    percent_sum += ended ? 100 : progress_percent(job);
    entries.push_back(member_entry(job, link_base));
  }
  document["status"] = status_name(sweep_status(members));
  document["progress"] = members.empty() ? 0 : percent_sum / static_cast<long>(members.size());
  document["counts"] = counts;
  document["members"] = entries;
  return document;
}

nlohmann::json sweep_list_document(const SweepPage& page, const std::string& link_base) {
  nlohmann::json sweeps = nlohmann::json::array();
  for (const SweepRecord& sweep : page.sweeps) sweeps.push_back(brief(sweep, link_base));
  return {{"sweeps", sweeps},
          {"numberMatched", page.matched},
          {"numberReturned", page.sweeps.size()},
          {"links", {link(link_base + "/sweeps", "self", "application/json", "every sweep")}}};
}

}  // namespace slopesph::service
