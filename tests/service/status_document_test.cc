// The job status document: the run's warnings as summary.json lists them, only when there are
// some, and every key it can carry declared in the OpenAPI statusInfo schema.
#include "server/service/status_document.h"

#include <gtest/gtest.h>

#include "server/service/http_routes.h"
#include "server/service/sweep_document.h"

namespace slopesph::service {
namespace {

JobRecord finished_job(std::vector<Warning> warnings) {
  JobRecord job;
  job.id = "j1";
  job.status = JobStatus::successful;
  job.message = "finished with 2 warnings";
  job.created = job.started = job.finished = job.updated = "2026-01-01T00:00:00.000Z";
  job.progress = {"done", 25.0, 25.0, 400, std::nullopt};
  job.warnings = std::move(warnings);
  return job;
}

const std::vector<Warning> kTwoWarnings = {
    {"energy_balance", "the energy account closes to 2 %"},
    {"csph_fallbacks", "3 particle-steps used the plain gradient (det M \u2248 0)"}};

TEST(StatusDocument, ASuccessfulJobCarriesItsWarnings) {
  const nlohmann::json document = status_document(finished_job(kTwoWarnings), "");
  EXPECT_EQ(document.at("status"), "successful");
  EXPECT_EQ(document.at("message"), "finished with 2 warnings");
  EXPECT_EQ(document.at("progress"), 100);
  const nlohmann::json expected = nlohmann::json::parse(R"json([
      {"code": "energy_balance", "message": "the energy account closes to 2 %"},
      {"code": "csph_fallbacks",
       "message": "3 particle-steps used the plain gradient (det M \u2248 0)"}])json");
  EXPECT_EQ(document.at("warnings"), expected);
  // The job list shows each job as its status document.
  const nlohmann::json list =
      job_list_document({{finished_job(kTwoWarnings)}, {}}, "", "/jobs", "");
  EXPECT_EQ(list.at("jobs").at(0).at("warnings"), expected);
}

TEST(StatusDocument, NoWarningsNoKey) {
  JobRecord job = finished_job({});
  job.message = "finished";
  EXPECT_FALSE(status_document(job, "").contains("warnings"));
}

// A client follows each href as it is (owslib does), in the job list too.
TEST(StatusDocument, EveryLinkStartsWithTheLinkBase) {
  const std::string base = "http://example.org:8080";
  const nlohmann::json list =
      job_list_document({{finished_job({})}, {}}, base, "/jobs?limit=1", "/jobs?cursor=2");
  nlohmann::json links = list.at("links");
  for (const auto& link : list.at("jobs").at(0).at("links")) links.push_back(link);
  EXPECT_EQ(links.size(), 5u);  // self and next; the job's self, up and results
  for (const auto& link : links) {
    EXPECT_TRUE(link.at("href").get<std::string>().starts_with(base + "/jobs")) << link;
  }
}

TEST(StatusDocument, EveryKeyIsDeclaredInTheOpenApiSchema) {
  const nlohmann::json& schema = openapi_document().at("components").at("schemas").at("statusInfo");
  const nlohmann::json& properties = schema.at("properties");
  JobRecord failed = finished_job({});
  failed.status = JobStatus::failed;
  failed.failure = Failure{FailureReason::timeout, "too long"};
  for (const JobRecord& job : {finished_job(kTwoWarnings), failed}) {
    const nlohmann::json document = status_document(job, "");
    for (const auto& [key, value] : document.items()) {
      EXPECT_TRUE(properties.contains(key)) << key << " is not in openapi.json's statusInfo";
    }
  }
  const nlohmann::json& items = properties.at("warnings").at("items");
  EXPECT_EQ(properties.at("warnings").at("type"), "array");
  EXPECT_EQ(items.at("required"), nlohmann::json({"code", "message"}));
  EXPECT_EQ(items.at("properties").at("code").at("type"), "string");
  EXPECT_EQ(items.at("properties").at("message").at("type"), "string");
}

// A sweep's status says the worst that happened to its members once they have all ended.
TEST(SweepDocument, StatusIsTheWorstOutcomeOnceEveryMemberEnded) {
  const auto members = [](std::initializer_list<JobStatus> statuses) {
    std::vector<JobRecord> jobs;
    for (const JobStatus status : statuses) {
      JobRecord job;
      job.status = status;
      jobs.push_back(job);
    }
    return jobs;
  };
  using S = JobStatus;
  EXPECT_EQ(sweep_status(members({S::accepted, S::accepted})), S::accepted);
  EXPECT_EQ(sweep_status(members({S::accepted, S::successful})), S::running);
  EXPECT_EQ(sweep_status(members({S::successful, S::successful})), S::successful);
  EXPECT_EQ(sweep_status(members({S::successful, S::dismissed})), S::dismissed);
  EXPECT_EQ(sweep_status(members({S::dismissed, S::failed, S::successful})), S::failed);
}

}  // namespace
}  // namespace slopesph::service
