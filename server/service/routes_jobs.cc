// Submitting, listing, watching and dismissing jobs; the dry-run validation.
#include "api/json_text.h"
#include "api/scenario_json.h"  // before httplib.h: it brings in Eigen
#include "server/service/http_routes.h"
#include "server/service/job_query_params.h"
#include "server/service/problem.h"
#include "server/service/service_context.h"
#include "server/service/status_document.h"
#include "server/service/submission.h"
#include "server/service/subscriber.h"
#include "solver/model_warnings.h"

#include <httplib.h>

namespace slopesph::service {
namespace {

// Stores the job, once per Idempotency-Key when the request has one; the created or replayed
// submission, or a 503 (queue full) or 422 (the key used for another scenario) problem.
Submission store_submission(ServiceContext& context, const httplib::Request& request,
                            const NewJob& job) {
  const std::optional<std::string> key = idempotency_key(request);
  Submission submission =
      key ? context.store.insert_once(job, *key, context.config.max_queued)
          : Submission{Submission::Outcome::created,
                       context.store.insert_accepted(job, context.config.max_queued)};
  if (!submission.job || submission.outcome == Submission::Outcome::queue_full) {
    throw_queue_full(context);
  }
  if (submission.outcome == Submission::Outcome::key_reused) {
    throw ProblemError({422, problem_type("idempotency-key-reused"), "Idempotency-Key reused",
                        "this Idempotency-Key was used in the last 24 h for job " +
                            submission.job->id + " with another scenario"});
  }
  return submission;
}

// `subscriber`: the execute request's, checked; its errors are reported with the scenario's.
void submit(ServiceContext& context, const httplib::Request& request, httplib::Response& response,
            const nlohmann::json& scenario, const std::string& pointer_prefix,
            ParsedSubscriber subscriber = {}) {
  const api::ParsedScenario parsed = context.contract.parse(scenario, context.config.limits);
  if (!parsed.scenario || !subscriber.errors.empty()) {
    std::vector<api::FieldError> errors = parsed.errors;
    for (auto& error : errors) error.pointer = pointer_prefix + error.pointer;
    errors.insert(errors.end(), subscriber.errors.begin(), subscriber.errors.end());
    throw_invalid(errors, "");
  }
  if (subscriber.subscriber) subscriber.subscriber->link_base = link_base(request);
  NewJob job = new_job(context, request, parsed);
  job.subscriber = subscriber.subscriber;
  const Submission submission = store_submission(context, request, job);
  const JobRecord& record = *submission.job;
  if (submission.outcome == Submission::Outcome::created) {
    context.log.job(record.id, "accepted",
                    {{"total_simulated_s", job.total_time_s}, {"tags", parsed.tags}});
    context.pool.notify_submitted();
  }
  response.set_header("Location", "/jobs/" + record.id);
  // Every execution is asynchronous; say so when the client asked (OGC Prefer: respond-async).
  if (request.get_header_value("Prefer").find("respond-async") != std::string::npos) {
    response.set_header("Preference-Applied", "respond-async");
  }
  const int status = submission.outcome == Submission::Outcome::replayed ? 200 : 201;
  send_json(response, status, status_document(record, link_base(request)));
}

void submit_execute_request(ServiceContext& context, const httplib::Request& request,
                            httplib::Response& response, const RouteInput& input) {
  if (input.path[0] != kProcessId) throw ProblemError(no_such_process());
  const nlohmann::json document = parse_body(input.body);
  if (!document.is_object() || !document.contains("inputs")) {
    throw_invalid({{"/inputs", "required: the scenario document, {\"inputs\": {...}}"}}, "");
  }
  ParsedSubscriber subscriber;
  if (document.contains("subscriber")) subscriber = parse_subscriber(document.at("subscriber"));
  submit(context, request, response, document.at("inputs"), "/inputs", std::move(subscriber));
}

void list_jobs(ServiceContext& context, const httplib::Request& request,
               httplib::Response& response) {
  JobQuery query;
  query.limit = kDefaultPageSize;
  query.owner = request_owner(context, request);
  std::string filters;
  read_job_query(request.params, query, filters);
  const JobPage page = context.store.list(query);
  const std::string base = "/jobs?limit=" + std::to_string(query.limit) + filters;
  std::string self = base;
  if (query.before_sequence) self += "&cursor=" + std::to_string(*query.before_sequence);
  const std::string next =
      page.next_cursor ? base + "&cursor=" + std::to_string(*page.next_cursor) : "";
  send_json(response, 200, job_list_document(page, link_base(request), self, next));
}

void validate(ServiceContext& context, httplib::Response& response, const std::string& body) {
  const api::ParsedScenario parsed =
      context.contract.parse(parse_body(body), context.config.limits);
  if (!parsed.scenario) throw_invalid(parsed.errors, "");
  // The model's warnings, known before the first step: what the run's status would carry.
  const nlohmann::json warnings = warnings_to_json(model_warnings(*parsed.scenario));
  send_json(response, 200,
            {{"valid", true},
             {"estimate", context.contract.estimate_json(parsed.estimate)},
             {"warnings", warnings},
             {"scenario", parsed.normalized}});
}

}  // namespace

std::vector<Route> job_routes(ServiceContext& context) {
  ServiceContext* c = &context;
  std::vector<Route> routes;
  routes.push_back(
      {"POST", "/processes/{processID}/execution", true,
       [c](const httplib::Request& request, httplib::Response& response, const RouteInput& input) {
         submit_execute_request(*c, request, response, input);
       }});
  routes.push_back(
      {"POST", "/jobs", true,
       [c](const httplib::Request& request, httplib::Response& response, const RouteInput& input) {
         submit(*c, request, response, parse_body(input.body), "");
       }});
  routes.push_back({"GET", "/jobs", true,
                    [c](const httplib::Request& request, httplib::Response& response,
                        const RouteInput&) { list_jobs(*c, request, response); }});
  routes.push_back(
      {"GET", "/jobs/{jobID}", true,
       [c](const httplib::Request& request, httplib::Response& response, const RouteInput& input) {
         send_json(response, 200,
                   status_document(visible_job(*c, request, input.path[0]), link_base(request)));
       }});
  routes.push_back(
      {"DELETE", "/jobs/{jobID}", true,
       [c](const httplib::Request& request, httplib::Response& response, const RouteInput& input) {
         const JobRecord job = visible_job(*c, request, input.path[0]);
         if (job.status != JobStatus::dismissed) {  // DELETE is idempotent; its log line too
           c->log.job(job.id, "dismiss requested", {{"status_before", status_name(job.status)}});
         }
         c->pool.dismiss(job.id);
         const JobRecord now = c->store.find(job.id, std::nullopt).value_or(job);
         send_json(response, 200, status_document(now, link_base(request)));
       }});
  routes.push_back({"POST", "/validate", false,
                    [c](const httplib::Request&, httplib::Response& response,
                        const RouteInput& input) { validate(*c, response, input.body); }});
  return routes;
}

}  // namespace slopesph::service
