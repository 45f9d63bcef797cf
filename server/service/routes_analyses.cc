// Analyses answered in the request, beside the asynchronous SPH jobs: POST
// /analyses/limit-equilibrium, the limit equilibrium of a scenario's slope (docs/service.md).
// Not an OGC process: those are asynchronous jobs here, with a stored status and results; this
// one is a pure function of the document, answered within the request.
#include <atomic>
#include <limits>
#include <string>

#include "api/json_text.h"
#include "api/scenario_json.h"  // before httplib.h: it brings in Eigen
#include "server/service/http_routes.h"
#include "server/service/problem.h"
#include "server/service/service_context.h"
#include "server/service/submission.h"

#include <httplib.h>

namespace slopesph::service {
namespace {

// One of config.max_concurrent_analyses places for the length of a request, or 503 busy.
class AnalysisPlace {
 public:
  explicit AnalysisPlace(ServiceContext& context) : running_(context.analyses_running) {
    const int limit = context.config.max_concurrent_analyses;
    if (running_.fetch_add(1) < limit) return;
    running_.fetch_sub(1);
    throw ProblemError({503, problem_type("busy"), "Server busy",
                        std::to_string(limit) + " limit-equilibrium analyses are running, this "
                        "server's limit (--max-concurrent-analyses); retry in a moment",
                        nlohmann::json::object(), {{"Retry-After", "1"}}});
  }
  ~AnalysisPlace() { running_.fetch_sub(1); }
  AnalysisPlace(const AnalysisPlace&) = delete;
  AnalysisPlace& operator=(const AnalysisPlace&) = delete;

 private:
  std::atomic<int>& running_;
};

void limit_equilibrium(ServiceContext& context, httplib::Response& response,
                       const RouteInput& input) {
  // Its query parameters are refused with every POST's (http_server.cc: admit).
  if (!context.contract.limit_equilibrium) {
    throw ProblemError(problem_for_status(503));  // a build (or test) without the analysis
  }
  // No particle or step budget: no SPH runs here, only circles over the outline (their budget
  // is --max-analysis-slices).
  const api::Limits unlimited{std::numeric_limits<long>::max(), std::numeric_limits<long>::max()};
  const api::ParsedScenario parsed = context.contract.parse(parse_body(input.body), unlimited);
  if (!parsed.scenario) throw_invalid(parsed.errors, "");
  if (parsed.scenario->materials.size() != 1)  // stability/limit_equilibrium.h: one soil
    throw_invalid({{"/materials", "limit equilibrium covers one soil; give `material`"}}, "");
  // The searches run in this thread: a budget of work, not of particles, bounds how long, and
  // the places how many at once.
  const AnalysisPlace place(context);
  const ScenarioContract::AnalysisAnswer analysis =
      context.contract.limit_equilibrium(*parsed.scenario, context.config.max_analysis_slices);
  if (!analysis.refused.empty()) throw_invalid(analysis.refused, "");
  send_json(response, 200, analysis.answer);
}

}  // namespace

std::vector<Route> analysis_routes(ServiceContext& context) {
  ServiceContext* c = &context;
  return {{"POST", "/analyses/limit-equilibrium", true,
           [c](const httplib::Request&, httplib::Response& response,
               const RouteInput& input) { limit_equilibrium(*c, response, input); }}};
}

}  // namespace slopesph::service
