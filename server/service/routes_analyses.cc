// Analyses answered in the request, beside the asynchronous SPH jobs: POST
// /analyses/limit-equilibrium, the limit equilibrium of a scenario's slope (docs/service.md).
// Not an OGC process: those are asynchronous jobs here, with a stored status and results; this
// one is a pure function of the document, answered within the request.
#include <limits>

#include "api/scenario_json.h"  // before httplib.h: it brings in Eigen
#include "server/service/http_routes.h"
#include "server/service/problem.h"
#include "server/service/service_context.h"
#include "server/service/submission.h"

#include <httplib.h>

namespace slopesph::service {
namespace {

void limit_equilibrium(const ServiceContext& context, httplib::Response& response,
                       const RouteInput& input) {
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
  // The searches run in this thread: a budget of work, not of particles, bounds how long.
  const ScenarioContract::AnalysisAnswer analysis =
      context.contract.limit_equilibrium(*parsed.scenario, context.config.max_analysis_slices);
  if (!analysis.refused.empty()) throw_invalid(analysis.refused, "");
  send_json(response, 200, analysis.answer);
}

}  // namespace

std::vector<Route> analysis_routes(ServiceContext& context) {
  ServiceContext* c = &context;
  return {{"POST", "/analyses/limit-equilibrium", true,
           [c](const httplib::Request&, httplib::Response& response, const RouteInput& input) {
             limit_equilibrium(*c, response, input);
           }}};
}

}  // namespace slopesph::service
