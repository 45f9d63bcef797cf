#include "server/service/problem.h"

#include "server/service/status_document.h"

#include <httplib.h>

namespace slopesph::service {

std::string problem_type(const std::string& slug) { return "/problems/" + slug; }

nlohmann::json problem_json(const Problem& problem, const std::string& instance) {
  nlohmann::json document = problem.extra.is_object() ? problem.extra : nlohmann::json::object();
  document["type"] = problem.type;
  document["title"] = problem.title;
  document["status"] = problem.status;
  document["detail"] = problem.detail;
  document["instance"] = instance;
  return document;
}

std::string reply_text(const nlohmann::json& document) {
  return document.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

void send_problem(httplib::Response& response, const Problem& problem,
                  const std::string& instance) {
  response.status = problem.status;
  for (const auto& [name, value] : problem.headers) response.set_header(name, value);
  response.set_content(reply_text(problem_json(problem, instance)), "application/problem+json");
}

Problem problem_for_status(int status) {
  switch (status) {
    case 400:
      return {400, problem_type("bad-request"), "Bad request", "the request could not be parsed"};
    case 404:
      return {404, problem_type("not-found"), "Not found", "no such resource"};
    case 405:
      return {405, problem_type("method-not-allowed"), "Method not allowed",
              "this resource does not support this method"};
    case 408:
      return {408, problem_type("request-timeout"), "Request timeout",
              "the request's headers did not arrive in time"};
    case 413:
      return {413, problem_type("payload-too-large"), "Payload too large",
              "the request body exceeds the server's limit"};
    case 415:
      return {415, problem_type("unsupported-media-type"), "Unsupported media type",
              "the request body's encoding is not supported"};
    case 416:
      return {416, problem_type("range-not-satisfiable"), "Range not satisfiable",
              "the Range header cannot be satisfied"};
    case 431:
      return {431, problem_type("headers-too-large"), "Request header fields too large",
              "the request line and headers exceed the server's limit"};
    case 503:
      return {503, problem_type("unavailable"), "Service unavailable", "try again later"};
    default:
      break;
  }
  if (status >= 500) {
    return {status, problem_type("internal"), "Internal error",
            "the server failed; the details are in its log"};
  }
  return {status, problem_type("client-error"), "Client error", "the request was not accepted"};
}

Problem no_such_job(const std::string& id) {
  return {404, kNoSuchJob, "No such job", "there is no job " + id};
}

Problem no_such_process() {
  return {404, kNoSuchProcess, "No such process", std::string("the only process is ") + kProcessId};
}

Problem method_not_allowed(const std::string& method, const std::string& allowed) {
  return {405, problem_type("method-not-allowed"), "Method not allowed",
          method + " is not allowed here; allowed: " + allowed};
}

}  // namespace slopesph::service
