#include "server/service/http_server.h"

#include "api/json_text.h"
#include "server/service/problem.h"
#include "server/service/service_context.h"
#include "server/service/sqlite_db.h"

#include <httplib.h>

#include "server/service/guarded_server.h"  // httplib, after Eigen (glibc's _res)

#include <algorithm>
#include <cctype>
#include <cmath>
#include <chrono>
#include <cstdio>
#include <exception>
#include <optional>
#include <stdexcept>
#include <utility>

namespace slopesph::service {
namespace {

// The library's thread pool with a count of open connections, so that the pre-routing handler
// can tell when connections are waiting for a thread (the library's queue is unbounded).
class CountingThreadPool : public httplib::TaskQueue {
 public:
  CountingThreadPool(std::size_t threads, std::shared_ptr<std::atomic<int>> open)
      : pool_(threads), open_(std::move(open)) {}
  void enqueue(std::function<void()> task) override {
    ++*open_;
    pool_.enqueue([task = std::move(task), open = open_] {
      task();
      --*open;
    });
  }
  void shutdown() override { pool_.shutdown(); }

 private:
  httplib::ThreadPool pool_;
  std::shared_ptr<std::atomic<int>> open_;
};

// Threads beyond --http-threads: while more connections are open than --http-threads, every
// request but a health check is answered 503 busy; without these spare threads a connection
// waiting for a thread would wait silently in the library's unbounded queue.
constexpr int kSheddingThreads = 4;

bool is_health_path(const std::string& path) {
  return path == "/livez" || path == "/readyz" || path == "/metrics";
}

// A header's value lower-cased, without parameters (";charset=utf-8") and surrounding blanks.
std::string header_token(const httplib::Request& request, const char* name) {
  std::string value = request.get_header_value(name);
  value = value.substr(0, value.find(';'));
  const auto blank = [](unsigned char c) { return std::isspace(c) != 0; };
  value.erase(value.begin(), std::find_if_not(value.begin(), value.end(), blank));
  value.erase(std::find_if_not(value.rbegin(), value.rend(), blank).base(), value.end());
  std::transform(value.begin(), value.end(), value.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return value;
}

// Every body this service reads is a JSON document, sent as it is or gzip- or deflate-encoded
// (the library inflates those): anything else is refused before its body is read.
std::optional<Problem> unsupported_body(const httplib::Request& request) {
  const std::string type = header_token(request, "Content-Type");
  const bool json =
      type == "application/json" || (type.starts_with("application/") && type.ends_with("+json"));
  const auto refusal = [](const std::string& detail) {
    return Problem{415, problem_type("unsupported-media-type"), "Unsupported media type", detail};
  };
  if (!json) {
    return refusal("the body must be a JSON document sent with Content-Type: application/json" +
                   (type.empty() ? std::string(" (the request has none)")
                                 : ", not " + api::utf8_prefix(type, 80)));
  }
  // Exactly as the library compares it (it inflates "gzip" and "deflate", not "GZIP"), so what
  // passes here is what it decodes.
  const std::string encoding = request.get_header_value("Content-Encoding");
  if (!encoding.empty() && encoding != "identity" && encoding != "gzip" && encoding != "deflate") {
    return refusal("Content-Encoding " + api::utf8_prefix(encoding, 80) +
                   " is not supported: send the body as it is, gzip or deflate");
  }
  return std::nullopt;
}

// The job a request concerns, for its log line: the id in a /jobs/{id} path, or the Location of
// a job just created; empty for the rest.
std::string job_of(const httplib::Request& request, const httplib::Response& response) {
  static const std::string prefix = "/jobs/";
  const std::string& path =
      request.path.starts_with(prefix) ? request.path : response.get_header_value("Location");
  if (!path.starts_with(prefix)) return "";
  const std::string rest = path.substr(prefix.size());
  return api::utf8_prefix(rest.substr(0, rest.find('/')), 64);
}

// The body was not (fully) read: the connection cannot carry another request.
void close_after(httplib::Response& response) {
  if (response.get_header_value("Connection") != "close")
    response.set_header("Connection", "close");
  GuardedServer::close_after_this_response();
}

// Above this, a body's parsed document (a 5 MB scenario of a million values is ~130 MB of JSON
// nodes) is given back to the system once its answer is sent (GuardedServer::trim_after_this_
// response).
constexpr std::size_t kLargeBodyBytes = 1 << 20;

// Whether the request announces a body (RFC 9112 section 6.3): any that is not read leaves the
// connection carrying bytes that are not a request.
bool has_body(const httplib::Request& request) {
  return request.has_header("Transfer-Encoding") ||
         (request.has_header("Content-Length") &&
          request.get_header_value("Content-Length") != "0");
}

// The POST request this thread is serving (each request is served on one thread from its first
// byte to its answer, guarded_server.h): the route the pre-routing handler matched, whose body
// the library's one POST handler then reads, and whether that body has been read, so that a
// refusal before it closes the connection.
struct PendingPost {
  const Route* route = nullptr;
  RouteInput input;
  bool body_read = false;
};
thread_local PendingPost pending_post;

std::unique_ptr<GuardedServer> make_server(ServiceContext& context, const HttpOptions& options,
                                           std::shared_ptr<std::atomic<int>> open) {
  const StreamLimits limits{.max_header_bytes = options.max_header_bytes,
                            .read_timeout = std::chrono::seconds(options.read_timeout_s),
                            .write_timeout = std::chrono::seconds(options.read_timeout_s)};
  ConnectionHooks hooks{
      .give_way = [open, threads = options.threads] { return *open > threads; },
      .refused = [&context](int status) { context.requests.count(status); },
      .refusal_body =
          [](int status) { return reply_text(problem_json(problem_for_status(status), "")); },
  };
  return std::make_unique<GuardedServer>(limits, std::move(hooks));
}

}  // namespace

struct HttpServer::Counters {
  std::shared_ptr<std::atomic<int>> open_connections = std::make_shared<std::atomic<int>>(0);
};

HttpServer::HttpServer(ServiceContext& context, const HttpOptions& options)
    : context_(context),
      options_(options),
      counters_(std::make_shared<Counters>()),
      server_(make_server(context, options, counters_->open_connections)) {
  const auto threads = static_cast<std::size_t>(options_.threads + kSheddingThreads);
  auto open = counters_->open_connections;
  server_->new_task_queue = [threads, open] { return new CountingThreadPool(threads, open); };
  // Without it every answer after the first on a keep-alive connection waited ~40 ms (Nagle
  // against the client's delayed ACK): 44 ms per poll against 1.3 ms on a new connection. The
  // accepted sockets inherit it from the listening one (Linux; measured, docs/service.md).
  server_->set_tcp_nodelay(true);
  server_->set_read_timeout(options_.read_timeout_s, 0);
  server_->set_write_timeout(options_.read_timeout_s, 0);
  server_->set_keep_alive_timeout(options_.keep_alive_timeout_s);
  server_->set_keep_alive_max_count(static_cast<std::size_t>(options_.keep_alive_max_requests));
  server_->set_payload_max_length(context_.config.max_request_bytes);
  // cpp-httplib's default sets SO_REUSEPORT, with which a second service binds the same port and
  // the kernel shares the connections between the two; SO_REUSEADDR alone refuses a port in use
  // and still allows a restart while old connections linger in TIME_WAIT.
  server_->set_socket_options([](socket_t sock) {
    int yes = 1;
    setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  });
  for (Route& route : all_routes(context_)) {
    std::regex pattern(path_regex(route.path));
    routes_.push_back({std::move(route), std::move(pattern)});
  }
  install_guards();
  install_post_reader();
}

HttpServer::~HttpServer() = default;

int HttpServer::bind(const std::string& host, int port) {
  const int bound =
      port == 0 ? server_->bind_to_any_port(host) : (server_->bind_to_port(host, port) ? port : -1);
  if (bound > 0) server_->widen_backlog();
  return bound;
}

bool HttpServer::serve() { return server_->listen_after_bind(); }
void HttpServer::stop() { server_->stop(); }
bool HttpServer::is_running() const { return server_->is_running(); }

const Route& HttpServer::match(const httplib::Request& request, RouteInput& input) const {
  const std::string wanted = request.method == "HEAD" ? "GET" : request.method;
  const Route* found = nullptr;
  std::string allowed;
  for (const CompiledRoute& compiled : routes_) {
    std::smatch segments;
    if (!std::regex_match(request.path, segments, compiled.pattern)) continue;
    allowed += allowed.empty() ? "" : ", ";
    allowed += compiled.route.method == "GET" ? "GET, HEAD" : compiled.route.method;
    if (compiled.route.method != wanted) continue;
    found = &compiled.route;
    for (std::size_t i = 1; i < segments.size(); ++i) input.path.push_back(segments[i].str());
  }
  if (allowed.empty()) throw ProblemError(problem_for_status(404));
  if (found == nullptr) {
    Problem refusal = method_not_allowed(request.method, allowed);
    refusal.headers.emplace_back("Allow", allowed);
    throw ProblemError(std::move(refusal));
  }
  return *found;
}

void HttpServer::admit(const httplib::Request& request, const Route& route) const {
  if (*counters_->open_connections > options_.threads && !is_health_path(request.path)) {
    throw ProblemError({503,
                        problem_type("busy"),
                        "Server busy",
                        "every connection thread is taken; retry in a moment",
                        nlohmann::json::object(),
                        {{"Retry-After", "1"}, {"Connection", "close"}}});
  }
  if (route.needs_token && context_.tokens.enabled() &&
      !context_.tokens.owner_of(request.get_header_value("Authorization"))) {
    throw ProblemError({401,
                        problem_type("unauthorized"),
                        "Unauthorized",
                        "this resource needs an 'Authorization: Bearer TOKEN' header with a valid "
                        "token",
                        nlohmann::json::object(),
                        {{"WWW-Authenticate", "Bearer realm=\"slopesph\""}}});
  }
  if (request.method != "POST") return;
  // No POST takes a query parameter (the document is the body): ?kh=0.3 or ?async=false would
  // otherwise be ignored without a word, and the answer taken for one that read it. Refused
  // before the body is read, so the connection closes with the answer.
  if (!request.params.empty()) {
    throw ProblemError({400,
                        problem_type("invalid-parameter"),
                        "Invalid query parameter",
                        "unknown parameter '" + api::utf8_prefix(request.params.begin()->first, 40) +
                            "'; POST " + route.path + " takes none: the document is the body",
                        nlohmann::json::object(),
                        {{"Connection", "close"}}});
  }
  if (const std::optional<Problem> problem = unsupported_body(request))
    throw ProblemError(*problem);
  if (!request.has_header("Content-Length") && !request.has_header("Transfer-Encoding")) {
    // Without either, the library would read the body until the client closes.
    throw ProblemError({411,
                        problem_type("length-required"),
                        "Length required",
                        "a POST needs a Content-Length (or a chunked body)",
                        nlohmann::json::object(),
                        {{"Connection", "close"}}});
  }
  const std::string length = request.get_header_value("Content-Length");
  if (!length.empty() &&
      std::strtoull(length.c_str(), nullptr, 10) > context_.config.max_request_bytes) {
    throw ProblemError(problem_for_status(413));
  }
}

// Every request is routed here, once: refusals (thrown, and sent by the exception handler below),
// then GET and DELETE answered at once; a POST goes on to the library's one POST handler
// (install_post_reader), which reads its body.
void HttpServer::install_guards() {
  server_->set_pre_routing_handler(
      [this](const httplib::Request& request, httplib::Response& response) {
        pending_post = PendingPost{};
        RouteInput input;
        const Route& route = match(request, input);
        admit(request, route);
        if (request.method == "POST") {
          pending_post = PendingPost{&route, std::move(input), false};
          return httplib::Server::HandlerResponse::Unhandled;
        }
        if (has_body(request)) close_after(response);  // a GET or DELETE body is never read
        route.handler(request, response, input);
        return httplib::Server::HandlerResponse::Handled;
      });

  // Bodies for statuses the library sets itself (400 on a malformed request, 414, 416): it sets
  // them before any body is read, so the connection ends with the answer.
  server_->set_error_handler(httplib::Server::HandlerWithResponse(
      [](const httplib::Request& request, httplib::Response& response) {
        if (!response.body.empty() || response.content_length_ > 0) {
          return httplib::Server::HandlerResponse::Unhandled;
        }
        close_after(response);
        send_problem(response, problem_for_status(response.status), request.path);
        return httplib::Server::HandlerResponse::Handled;
      }));

  // Never the exception's text to the client (the library would put it in a header).
  server_->set_exception_handler([this](const httplib::Request& request,
                                        httplib::Response& response, std::exception_ptr error) {
    // A refused request whose body was not read: what follows on the connection is not a request.
    if (has_body(request) && !pending_post.body_read) close_after(response);
    send_problem(response, problem_for(error, request), request.path);
    if (response.get_header_value("Connection") == "close") close_after(response);
  });

  // Expect: 100-continue: the refusals that need no body are answered before the client sends
  // it, instead of after a "100 Continue" that started a body nobody will read.
  server_->set_expect_100_continue_handler(
      [this](const httplib::Request& request, httplib::Response& response) {
        try {
          RouteInput input;
          admit(request, match(request, input));
          return 100;
        } catch (const ProblemError& refusal) {
          close_after(response);
          send_problem(response, refusal.problem(), request.path);
          return refusal.problem().status;
        }
      });

  server_->set_logger([this](const httplib::Request& request, const httplib::Response& response) {
    context_.requests.count(response.status);
    log_request(request, response);
  });
}

Problem HttpServer::problem_for(std::exception_ptr error, const httplib::Request& request) const {
  const auto log = [&](const char* event, const char* what) {
    context_.log.service(event, {{"method", request.method},
                                 {"path", api::utf8_prefix(request.path, 200)},
                                 {"detail", what}});
  };
  try {
    std::rethrow_exception(error);
  } catch (const ProblemError& refusal) {
    return refusal.problem();
  } catch (const DatabaseBusy& busy) {
    // Another process holds the store's lock: nothing is wrong with the request.
    log("store busy", busy.what());
    return {503,
            problem_type("store-busy"),
            "Store busy",
            "the job store is locked by another process; retry later",
            nlohmann::json::object(),
            {{"Retry-After", std::to_string(context_.config.retry_after_s)}}};
  } catch (const std::exception& caught) {
    log("internal error", caught.what());
  } catch (...) {
    log("internal error", "unknown exception");
  }
  return problem_for_status(500);
}

void HttpServer::log_request(const httplib::Request& request,
                             const httplib::Response& response) const {
  const double elapsed_ms = std::chrono::duration<double, std::milli>(
                                std::chrono::steady_clock::now() - GuardedServer::request_started())
                                .count();
  nlohmann::ordered_json fields = {{"method", request.method},
                                   {"path", api::utf8_prefix(request.path, 200)},
                                   {"status", response.status},
                                   {"duration_ms", std::round(elapsed_ms * 1000.0) / 1000.0},
                                   {"remote", request.remote_addr}};
  if (const std::string job = job_of(request, response); !job.empty()) fields["job"] = job;
  context_.log.service("request", fields);
}

void HttpServer::install_post_reader() {
  const std::size_t limit = context_.config.max_request_bytes;
  // Read through a bounded receiver: the library's payload limit holds for Content-Length only,
  // not for chunked bodies nor for what a gzip body inflates to.
  server_->Post(".*", [limit](const httplib::Request& request, httplib::Response& response,
                              const httplib::ContentReader& read) {
    if (pending_post.route == nullptr) throw std::logic_error("POST not matched before its body");
    std::string& body = pending_post.input.body;
    bool too_large = false;
    const bool complete = read([&](const char* data, std::size_t size) {
      too_large = body.size() + size > limit;
      if (!too_large) body.append(data, size);
      return !too_large;
    });
    if (too_large) throw ProblemError(problem_for_status(413));
    if (!complete) {
      throw ProblemError({400, problem_type("unreadable-body"), "Unreadable body",
                          "the request body could not be read or decoded"});
    }
    pending_post.body_read = true;
    if (body.size() > kLargeBodyBytes) GuardedServer::trim_after_this_response();
    // The body leaves the thread-local state, so that it is freed with this request.
    const RouteInput input = std::exchange(pending_post.input, {});
    pending_post.route->handler(request, response, input);
  });
}

}  // namespace slopesph::service
