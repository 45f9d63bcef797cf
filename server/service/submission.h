// What submitting a job and submitting a sweep share: the body read as JSON, the client's
// Idempotency-Key, fresh ids, and the job row made from a validated scenario.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/scenario_json.h"  // before httplib.h: it brings in Eigen
#include "server/service/job_store.h"

namespace httplib {
struct Request;
}

namespace slopesph::service {

struct ServiceContext;

// The body as JSON; a 400 problem (ProblemError) if it is not.
nlohmann::json parse_body(const std::string& body);
// The client's Idempotency-Key: printable ASCII, 1 to 255 characters; a 400 problem otherwise.
std::optional<std::string> idempotency_key(const httplib::Request& request);
// 128 random bits as hex, from /dev/urandom: ids are not guessable.
std::string new_id();
// The job row of a valid scenario (parsed.scenario set), owned by the request's token.
NewJob new_job(const ServiceContext& context, const httplib::Request& request,
               const api::ParsedScenario& parsed);
// The 422 problem of an invalid document, its errors' pointers under `pointer_prefix`.
[[noreturn]] void throw_invalid(std::vector<api::FieldError> errors,
                                const std::string& pointer_prefix);
// A 503 problem with Retry-After: `max_queued` jobs already wait.
[[noreturn]] void throw_queue_full(const ServiceContext& context);

}  // namespace slopesph::service
