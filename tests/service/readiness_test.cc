// /readyz answers 503 (problem document, Retry-After) until start-up recovery is done and the
// workers run (service_runtime.cc sets ServiceContext::ready), then 200; /livez is 200 throughout.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "server/service/http_routes.h"
#include "server/service/problem.h"
#include "server/service/service_context.h"
#include "tests/service/fake_service.h"

// After every project header: they may include Eigen, which httplib.h breaks (glibc _res).
#include <httplib.h>

namespace slopesph::service {
namespace {

httplib::Response answer(ServiceContext& context, const std::string& path) {
  for (const Route& route : all_routes(context)) {
    if (route.method != "GET" || route.path != path) continue;
    httplib::Request request;
    request.method = "GET";
    request.path = path;
    httplib::Response response;
    try {
      route.handler(request, response, {});
    } catch (const ProblemError& refusal) {  // as the server's exception handler sends it
      send_problem(response, refusal.problem(), path);
    }
    return response;
  }
  ADD_FAILURE() << "no route GET " << path;
  return {};
}

TEST(Readiness, NotReadyUntilRecoveryIsDone) {
  testing::FakeService service("readiness");
  ServiceContext& context = service.context;
  const httplib::Response before = answer(context, "/readyz");
  EXPECT_EQ(before.status, 503);
  EXPECT_EQ(before.get_header_value("Content-Type"), "application/problem+json");
  EXPECT_EQ(before.get_header_value("Retry-After"), "1");
  EXPECT_EQ(nlohmann::json::parse(before.body).at("status"), 503);
  EXPECT_EQ(answer(context, "/livez").status, 200);  // alive while recovering

  context.ready = true;  // what service_runtime does after recover_interrupted() and pool.start()
  EXPECT_EQ(answer(context, "/readyz").status, 200);
}

}  // namespace
}  // namespace slopesph::service
