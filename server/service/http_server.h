// The HTTP front of the service: cpp-httplib with our own connection loop (guarded_server.h) and
// limits in front of the routes. The pre-routing handler matches each request to its route once
// and decides 404/405/401/413/415/503 before any body is read; POST bodies are read through a
// bounded reader (chunked and gzip bodies included, which the library does not bound).
#pragma once

#include <atomic>
#include <exception>
#include <cstddef>
#include <memory>
#include <regex>
#include <string>
#include <vector>

#include "server/service/http_routes.h"
#include "server/service/problem.h"

namespace httplib {
struct Request;
struct Response;
}  // namespace httplib

namespace slopesph::service {

class GuardedServer;

struct HttpOptions {
  int threads = 16;         // connections served at once; each holds a thread while open
  int read_timeout_s = 10;  // a client that stops sending mid-request is dropped
  int keep_alive_timeout_s = 2;
  int keep_alive_max_requests = 1000;        // as nginx; an idle connection gives way anyway
  std::size_t max_header_bytes = 32 * 1024;  // request line and headers: more is 431
};

class HttpServer {
 public:
  HttpServer(ServiceContext& context, const HttpOptions& options);
  ~HttpServer();
  HttpServer(const HttpServer&) = delete;
  HttpServer& operator=(const HttpServer&) = delete;

  // Returns the port, or -1; port 0 picks a free one.
  int bind(const std::string& host, int port);
  // Serves until stop(); false if the socket failed.
  bool serve();
  void stop();
  bool is_running() const;

 private:
  struct CompiledRoute {
    Route route;
    std::regex pattern;
  };
  struct Counters;

  void install_post_reader();
  // The problem document for an error a route or a guard threw (every error goes through here).
  Problem problem_for(std::exception_ptr error, const httplib::Request& request) const;
  void log_request(const httplib::Request& request, const httplib::Response& response) const;
  void install_guards();
  // The route for the request, its path segments added to `input`; a 404 or 405 problem
  // (ProblemError) if there is none.
  const Route& match(const httplib::Request& request, RouteInput& input) const;
  // A 503, 401, 415 or 413 problem if the request may not go on to its route.
  void admit(const httplib::Request& request, const Route& route) const;

  ServiceContext& context_;
  HttpOptions options_;
  std::vector<CompiledRoute> routes_;
  std::shared_ptr<Counters> counters_;
  std::unique_ptr<GuardedServer> server_;
};

}  // namespace slopesph::service
