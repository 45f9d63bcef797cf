// Liveness, readiness and Prometheus metrics.
#include "server/service/http_routes.h"
#include "server/service/problem.h"
#include "server/service/service_context.h"

#include <httplib.h>

#include <sstream>

namespace slopesph::service {
namespace {

void metric_header(std::ostringstream& out, const char* name, const char* type, const char* help) {
  out << "# HELP " << name << ' ' << help << "\n# TYPE " << name << ' ' << type << '\n';
}

std::string render_metrics(const ServiceContext& context) {
  std::ostringstream out;
  const auto counts = context.store.count_by_status();
  metric_header(out, "slopesph_jobs", "gauge", "Jobs in the store, by status.");
  for (const auto& [status, count] : counts) {
    out << "slopesph_jobs{status=\"" << status_name(status) << "\"} " << count << '\n';
  }
  metric_header(out, "slopesph_queue_depth", "gauge", "Accepted jobs waiting for a worker.");
  out << "slopesph_queue_depth " << counts.at(JobStatus::accepted) << '\n';
  metric_header(out, "slopesph_queue_capacity", "gauge", "Accepted jobs allowed to wait.");
  out << "slopesph_queue_capacity " << context.config.max_queued << '\n';

  const PoolStatistics pool = context.pool.statistics();
  metric_header(out, "slopesph_workers", "gauge", "Worker threads.");
  out << "slopesph_workers " << context.workers << '\n';
  metric_header(out, "slopesph_workers_busy", "gauge", "Workers running a solver now.");
  out << "slopesph_workers_busy " << pool.running << '\n';
  metric_header(out, "slopesph_solver_steps_per_second", "gauge",
                "Solver time steps per wall second, summed over running jobs.");
  out << "slopesph_solver_steps_per_second " << pool.solver_steps_per_second << '\n';
  metric_header(out, "slopesph_solver_steps_total", "counter",
                "Solver time steps taken since the server started.");
  out << "slopesph_solver_steps_total " << pool.solver_steps_total << '\n';

  metric_header(out, "slopesph_analyses_running", "gauge",
                "POST /analyses/limit-equilibrium requests being answered now.");
  out << "slopesph_analyses_running " << context.analyses_running << '\n';
  metric_header(out, "slopesph_http_requests_total", "counter", "HTTP responses, by status code.");
  for (const auto& [code, count] : context.requests.snapshot()) {
    out << "slopesph_http_requests_total{code=\"" << code << "\"} " << count << '\n';
  }
  metric_header(out, "slopesph_ready", "gauge", "1 once start-up recovery is done.");
  out << "slopesph_ready " << (context.ready ? 1 : 0) << '\n';
  return out.str();
}

}  // namespace

std::vector<Route> health_routes(ServiceContext& context) {
  ServiceContext* c = &context;
  return {
      {"GET", "/livez", false,
       [](const httplib::Request&, httplib::Response& response, const RouteInput&) {
         send_json(response, 200, {{"status", "alive"}});
       }},
      {"GET", "/readyz", false,
       [c](const httplib::Request&, httplib::Response& response, const RouteInput&) {
         if (!c->ready) {
           throw ProblemError({503,
                               problem_type("not-ready"),
                               "Not ready",
                               "start-up recovery of interrupted jobs is still running",
                               nlohmann::json::object(),
                               {{"Retry-After", "1"}}});
         }
         send_json(response, 200, {{"status", "ready"}});
       }},
      {"GET", "/metrics", !c->config.public_metrics,
       [c](const httplib::Request&, httplib::Response& response, const RouteInput&) {
         response.set_content(render_metrics(*c), "text/plain; version=0.0.4; charset=utf-8");
       }},
  };
}

}  // namespace slopesph::service
