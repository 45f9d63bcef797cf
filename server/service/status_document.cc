#include "server/service/status_document.h"

#include <algorithm>
#include <cmath>

namespace slopesph::service {

nlohmann::json link(const std::string& href, const std::string& rel, const std::string& type,
                    const std::string& title) {
  nlohmann::json document = {{"href", href}, {"rel", rel}, {"type", type}};
  if (!title.empty()) document["title"] = title;
  return document;
}

int progress_percent(const JobRecord& job) {
  if (job.status == JobStatus::successful) return 100;
  if (job.progress.total_time_s <= 0.0) return 0;
  const double percent = 100.0 * job.progress.simulated_time_s / job.progress.total_time_s;
  // 100 means "done": a job still writing its files says 99.
  return std::clamp(static_cast<int>(std::floor(percent)), 0, 99);
}

nlohmann::json status_document(const JobRecord& job, const std::string& link_base) {
  const std::string self = link_base + "/jobs/" + job.id;
  nlohmann::json document = {
      {"jobID", job.id},
      {"id", job.id},
      {"processID", kProcessId},
      {"type", "process"},
      {"status", status_name(job.status)},
      {"message", job.message},
      {"created", job.created},
      {"updated", job.updated},
      {"progress", progress_percent(job)},
      {"stage", job.progress.stage.empty() ? nlohmann::json() : nlohmann::json(job.progress.stage)},
      {"simulated_time_s", job.progress.simulated_time_s},
      {"total_time_s", job.progress.total_time_s},
      {"step", job.progress.step},
      {"eta_s", job.progress.eta_s ? nlohmann::json(*job.progress.eta_s) : nlohmann::json()},
      {"attempt", job.attempt},
      {"tags", job.tags},
  };
  if (!job.name.empty()) document["name"] = job.name;
  if (!job.started.empty()) document["started"] = job.started;
  if (!job.finished.empty()) document["finished"] = job.finished;
  if (job.failure) {
    document["failure"] = {{"reason", reason_name(job.failure->reason)},
                           {"retryable", is_retryable(job.failure->reason)},
                           {"detail", job.failure->detail}};
  }
  // Only when there are some: a client that sees the key knows there is something to read.
  if (!job.warnings.empty()) document["warnings"] = warnings_to_json(job.warnings);
  if (job.sweep) {
    document["sweep"] = {{"sweepID", job.sweep->sweep_id},
                         {"member", job.sweep->index},
                         {"varied", job.sweep->varied}};
  }
  nlohmann::json links = nlohmann::json::array();
  links.push_back(link(self, "self", "application/json", "this job's status"));
  links.push_back(link(link_base + "/jobs", "up", "application/json", "every job"));
  if (job.sweep) {
    links.push_back(link(link_base + "/sweeps/" + job.sweep->sweep_id, "collection",
                         "application/json", "the sweep this job is a member of"));
  }
  if (job.status == JobStatus::successful) {
    links.push_back(link(self + "/results", "http://www.opengis.net/def/rel/ogc/1.0/results",
                         "application/json", "the job's result files"));
  }
  document["links"] = links;
  return document;
}

nlohmann::json job_list_document(const JobPage& page, const std::string& link_base,
                                 const std::string& self_path, const std::string& next_path) {
  nlohmann::json jobs = nlohmann::json::array();
  for (const JobRecord& job : page.jobs) jobs.push_back(status_document(job, link_base));
  nlohmann::json links = nlohmann::json::array();
  links.push_back(link(link_base + self_path, "self", "application/json", "this page"));
  if (!next_path.empty()) {
    links.push_back(link(link_base + next_path, "next", "application/json", "next page"));
  }
  return {{"jobs", jobs},
          {"numberMatched", page.matched},
          {"numberReturned", page.jobs.size()},
          {"links", links}};
}

}  // namespace slopesph::service
