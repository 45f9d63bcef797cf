// RFC 9457 problem details (application/problem+json), the body of every error the service sends.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace httplib {
struct Response;
}

namespace slopesph::service {

// OGC API - Processes exception types, and our own for the rest.
inline constexpr const char* kNoSuchJob =
    "http://www.opengis.net/def/exceptions/ogcapi-processes-1/1.0/no-such-job";
inline constexpr const char* kNoSuchProcess =
    "http://www.opengis.net/def/exceptions/ogcapi-processes-1/1.0/no-such-process";
inline constexpr const char* kResultNotReady =
    "http://www.opengis.net/def/exceptions/ogcapi-processes-1/1.0/result-not-ready";

// Our problem types are relative URIs under /problems/, e.g. "/problems/invalid-scenario".
std::string problem_type(const std::string& slug);

struct Problem {
  int status = 500;
  std::string type;    // a URI; see above
  std::string title;   // short, the same for every problem of this type
  std::string detail;  // this occurrence, in one sentence
  nlohmann::json extra = nlohmann::json::object();                // e.g. {"errors": [...]}
  std::vector<std::pair<std::string, std::string>> headers = {};  // e.g. Retry-After, Allow
};

// What a route throws when it cannot answer a request: the server's one exception handler
// (http_server.cc) sends it, as it maps every other error, so no route builds its own refusal.
class ProblemError : public std::runtime_error {
 public:
  explicit ProblemError(Problem problem)
      : std::runtime_error(problem.title), problem_(std::move(problem)) {}
  const Problem& problem() const { return problem_; }

 private:
  Problem problem_;
};

nlohmann::json problem_json(const Problem& problem, const std::string& instance);
// The text of every JSON reply: indented, and with any ill-formed UTF-8 that reached a string
// (a quoted request byte, say) replaced by U+FFFD instead of a serialisation error.
std::string reply_text(const nlohmann::json& document);
// Sets status, headers, Content-Type and body of `response`.
void send_problem(httplib::Response& response, const Problem& problem, const std::string& instance);

// The default problem for a status code the library set without a body (400, 404, 413, 416...).
Problem problem_for_status(int status);

// Problems more than one route sends, built in one place.
Problem no_such_job(const std::string& id);
Problem no_such_process();
Problem method_not_allowed(const std::string& method, const std::string& allowed);

}  // namespace slopesph::service
