#include "server/service/submission.h"

#include "api/json_text.h"
#include "server/service/http_routes.h"
#include "server/service/problem.h"
#include "server/service/service_context.h"
#include "solver/ground_motion.h"

#include <httplib.h>

#include <algorithm>
#include <cstdio>
#include <random>

namespace slopesph::service {

std::string new_id() {
  std::random_device entropy;  // /dev/urandom
  std::string id;
  for (int i = 0; i < 4; ++i) {
    char chunk[9];
    std::snprintf(chunk, sizeof chunk, "%08x", static_cast<unsigned>(entropy()));
    id += chunk;
  }
  return id;
}

nlohmann::json parse_body(const std::string& body) {
  api::ParsedText parsed = api::parse_json_text(body);
  if (!parsed.document) {
    throw ProblemError({400, problem_type("malformed-json"), "Malformed JSON",
                        "the body is not JSON: " + parsed.error});
  }
  return std::move(*parsed.document);
}

void throw_invalid(std::vector<api::FieldError> errors, const std::string& pointer_prefix) {
  for (auto& error : errors) error.pointer = pointer_prefix + error.pointer;
  throw ProblemError(
      {422,
       problem_type("invalid-scenario"),
       "Invalid scenario",
       std::to_string(api::problem_count(errors)) + " problem(s) in the scenario; see errors",
       {{"errors", api::errors_to_json(errors)}}});
}

void throw_queue_full(const ServiceContext& context) {
  throw ProblemError(
      {503,
       problem_type("queue-full"),
       "Queue full",
       std::to_string(context.config.max_queued) + " jobs are already waiting; retry later",
       nlohmann::json::object(),
       {{"Retry-After", std::to_string(context.config.retry_after_s)}}});
}

std::optional<std::string> idempotency_key(const httplib::Request& request) {
  if (!request.has_header("Idempotency-Key")) return std::nullopt;
  const std::string key = request.get_header_value("Idempotency-Key");
  const bool printable =
      std::all_of(key.begin(), key.end(), [](unsigned char c) { return c >= 0x21 && c <= 0x7e; });
  if (key.empty() || key.size() > 255 || !printable) {
    throw ProblemError({400, problem_type("invalid-idempotency-key"), "Invalid Idempotency-Key",
                        "the key must be 1 to 255 printable ASCII characters without blanks"});
  }
  return key;
}

NewJob new_job(const ServiceContext& context, const httplib::Request& request,
               const api::ParsedScenario& parsed) {
  return {new_id(),
          request_owner(context, request).value_or(""),
          parsed.normalized.dump(),
          parsed.tags,
          parsed.scenario->gravity_loading.duration +
              shaking_duration(parsed.scenario->ground_motion),
          parsed.normalized.value("name", std::string()),
          std::nullopt};
}

}  // namespace slopesph::service
