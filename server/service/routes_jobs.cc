// Submitting, listing, watching and dismissing jobs; the dry-run validation.
#include "api/json_text.h"
#include "api/scenario_json.h"  // before httplib.h: it brings in Eigen
#include "server/service/http_routes.h"
#include "server/service/problem.h"
#include "server/service/service_context.h"
#include "server/service/status_document.h"
#include "solver/ground_motion.h"

#include <httplib.h>

#include <cstdio>
#include <random>

namespace slopesph::service {
namespace {

constexpr int kDefaultPageSize = 50;
constexpr int kMaxPageSize = 1000;

std::string new_job_id() {
  std::random_device entropy;  // /dev/urandom: ids are not guessable
  std::string id;
  for (int i = 0; i < 4; ++i) {
    char chunk[9];
    std::snprintf(chunk, sizeof chunk, "%08x", static_cast<unsigned>(entropy()));
    id += chunk;
  }
  return id;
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

// Parses the body as JSON, or answers 400 and returns nullopt.
std::optional<nlohmann::json> parse_body(const httplib::Request& request,
                                         httplib::Response& response, const std::string& body) {
  api::ParsedText parsed = api::parse_json_text(body);
  if (!parsed.document) {
    send_problem(response,
                 {400, problem_type("malformed-json"), "Malformed JSON",
                  "the body is not JSON: " + parsed.error},
                 request.path);
  }
  return std::move(parsed.document);
}

void send_invalid(const httplib::Request& request, httplib::Response& response,
                  std::vector<api::FieldError> errors, const std::string& pointer_prefix) {
  for (auto& error : errors) error.pointer = pointer_prefix + error.pointer;
  send_problem(response,
               {422,
                problem_type("invalid-scenario"),
                "Invalid scenario",
                std::to_string(api::problem_count(errors)) + " problem(s) in the scenario; see errors",
                {{"errors", api::errors_to_json(errors)}}},
               request.path);
}

void submit(ServiceContext& context, const httplib::Request& request, httplib::Response& response,
            const nlohmann::json& scenario, const std::string& pointer_prefix) {
  const api::ParsedScenario parsed = context.contract.parse(scenario, context.config.limits);
  if (!parsed.scenario) return send_invalid(request, response, parsed.errors, pointer_prefix);
  NewJob job{
      new_job_id(), request_owner(context, request).value_or(""), parsed.normalized.dump(),
      parsed.tags,
      parsed.scenario->gravity_loading.duration + shaking_duration(parsed.scenario->ground_motion)};
  const auto record = context.store.insert_accepted(job, context.config.max_queued);
  if (!record) {
    response.set_header("Retry-After", std::to_string(context.config.retry_after_s));
    send_problem(
        response,
        {503, problem_type("queue-full"), "Queue full",
         std::to_string(context.config.max_queued) + " jobs are already waiting; retry later"},
        request.path);
    return;
  }
  context.pool.notify_submitted();
  response.set_header("Location", "/jobs/" + record->id);
  // Every execution is asynchronous; say so when the client asked (OGC Prefer: respond-async).
  if (request.get_header_value("Prefer").find("respond-async") != std::string::npos) {
    response.set_header("Preference-Applied", "respond-async");
  }
  send_json(response, 201, status_document(*record, link_base(request)));
}

void submit_execute_request(ServiceContext& context, const httplib::Request& request,
                            httplib::Response& response, const std::string& body) {
  if (request.matches[1] != kProcessId) {
    return send_problem(
        response,
        {404, kNoSuchProcess, "No such process", "the only process is " + std::string(kProcessId)},
        request.path);
  }
  const auto document = parse_body(request, response, body);
  if (!document) return;
  if (!document->is_object() || !document->contains("inputs")) {
    return send_invalid(request, response,
                        {{"/inputs", "required: the scenario document, {\"inputs\": {...}}"}}, "");
  }
  submit(context, request, response, document->at("inputs"), "/inputs");
}

// Reads GET /jobs query parameters into `query`; answers 400 and returns false if one is invalid.
bool read_job_query(const httplib::Request& request, httplib::Response& response, JobQuery& query,
                    std::string& echo) {
  const auto reject = [&](const std::string& detail) {
    send_problem(response,
                 {400, problem_type("invalid-parameter"), "Invalid query parameter", detail},
                 request.path);
    return false;
  };
  for (const auto& [name, value] : request.params) {
    if (name == "status") {
      const auto status = parse_status(value);
      if (!status) return reject("status must be accepted|running|successful|failed|dismissed");
      query.statuses.push_back(*status);
    } else if (name == "tag") {
      const auto colon = value.find(':');
      if (value.empty() || colon == 0) return reject("tag must be KEY or KEY:VALUE");
      if (colon == std::string::npos) {
        query.tags.emplace_back(value, std::nullopt);
      } else {
        query.tags.emplace_back(value.substr(0, colon), value.substr(colon + 1));
      }
    } else if (name == "limit") {
      char* end = nullptr;
      const long limit = std::strtol(value.c_str(), &end, 10);
      if (value.empty() || *end != '\0' || limit < 1 || limit > kMaxPageSize) {
        return reject("limit must be an integer in [1, " + std::to_string(kMaxPageSize) + "]");
      }
      query.limit = static_cast<int>(limit);
      continue;
    } else if (name == "cursor") {
      char* end = nullptr;
      const long long cursor = std::strtoll(value.c_str(), &end, 10);
      if (value.empty() || *end != '\0' || cursor < 1) return reject("cursor is not one we sent");
      query.before_sequence = cursor;
      continue;
    } else {
      continue;  // unknown parameters (f=json, ...) are ignored, as OGC clients expect
    }
    echo += "&" + name + "=" + percent_encode(value);
  }
  return true;
}

void list_jobs(ServiceContext& context, const httplib::Request& request,
               httplib::Response& response) {
  JobQuery query;
  query.limit = kDefaultPageSize;
  query.owner = request_owner(context, request);
  std::string filters;
  if (!read_job_query(request, response, query, filters)) return;
  const JobPage page = context.store.list(query);
  const std::string base = "/jobs?limit=" + std::to_string(query.limit) + filters;
  std::string self = base;
  if (query.before_sequence) self += "&cursor=" + std::to_string(*query.before_sequence);
  const std::string next =
      page.next_cursor ? base + "&cursor=" + std::to_string(*page.next_cursor) : "";
  send_json(response, 200, job_list_document(page, link_base(request), self, next));
}

// The job named in the path, if this request may see it; otherwise answers 404.
std::optional<JobRecord> find_job(ServiceContext& context, const httplib::Request& request,
                                  httplib::Response& response) {
  const std::string id = request.matches[1];
  auto job = context.store.find(id, request_owner(context, request));
  if (!job) {
    send_problem(response, no_such_job(id), request.path);
  }
  return job;
}

void validate(ServiceContext& context, const httplib::Request& request, httplib::Response& response,
              const std::string& body) {
  const auto document = parse_body(request, response, body);
  if (!document) return;
  const api::ParsedScenario parsed = context.contract.parse(*document, context.config.limits);
  if (!parsed.scenario) return send_invalid(request, response, parsed.errors, "");
  send_json(response, 200,
            {{"valid", true},
             {"estimate", context.contract.estimate_json(parsed.estimate)},
             {"scenario", parsed.normalized}});
}

}  // namespace

std::vector<Route> job_routes(ServiceContext& context) {
  ServiceContext* c = &context;
  std::vector<Route> routes;
  routes.push_back(
      {"POST", "/processes/{processID}/execution", true,
       [c](const httplib::Request& request, httplib::Response& response, const std::string& body) {
         submit_execute_request(*c, request, response, body);
       }});
  routes.push_back(
      {"POST", "/jobs", true,
       [c](const httplib::Request& request, httplib::Response& response, const std::string& body) {
         if (const auto scenario = parse_body(request, response, body)) {
           submit(*c, request, response, *scenario, "");
         }
       }});
  routes.push_back({"GET", "/jobs", true,
                    [c](const httplib::Request& request, httplib::Response& response,
                        const std::string&) { list_jobs(*c, request, response); }});
  routes.push_back(
      {"GET", "/jobs/{jobID}", true,
       [c](const httplib::Request& request, httplib::Response& response, const std::string&) {
         if (const auto job = find_job(*c, request, response)) {
           send_json(response, 200, status_document(*job, link_base(request)));
         }
       }});
  routes.push_back(
      {"DELETE", "/jobs/{jobID}", true,
       [c](const httplib::Request& request, httplib::Response& response, const std::string&) {
         const auto job = find_job(*c, request, response);
         if (!job) return;
         c->pool.dismiss(job->id);
         send_json(response, 200,
                   status_document(*c->store.find(job->id, std::nullopt), link_base(request)));
       }});
  routes.push_back({"POST", "/validate", false,
                    [c](const httplib::Request& request, httplib::Response& response,
                        const std::string& body) { validate(*c, request, response, body); }});
  return routes;
}

}  // namespace slopesph::service
