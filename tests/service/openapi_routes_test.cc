// The OpenAPI document served at /api describes exactly the routes the server answers.
#include <gtest/gtest.h>

#include <set>
#include <utility>

#include "server/service/http_routes.h"
#include "server/service/result_files.h"
#include "server/service/service_context.h"
#include "tests/service/fake_service.h"

namespace slopesph::service {
namespace {

using Operation = std::pair<std::string, std::string>;  // path template, lower-case method

std::string lower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

TEST(OpenApi, DocumentsEveryRouteAndNothingElse) {
  testing::FakeService service("openapi");
  ServiceContext& context = service.context;
  std::set<Operation> served;
  for (const Route& route : all_routes(context)) served.emplace(route.path, lower(route.method));

  std::set<Operation> documented;
  const nlohmann::json& document = openapi_document();
  EXPECT_EQ(document.at("openapi").get<std::string>().substr(0, 2), "3.");
  for (const auto& [path, operations] : document.at("paths").items()) {
    for (const auto& [method, operation] : operations.items()) {
      if (method == "parameters") continue;
      documented.emplace(path, method);
      EXPECT_TRUE(operation.contains("responses")) << method << " " << path;
    }
  }
  EXPECT_EQ(served, documented);
}

TEST(OpenApi, RoutesThatNeedATokenDeclareBearerSecurity) {
  testing::FakeService service("openapi");
  ServiceContext& context = service.context;
  const nlohmann::json& paths = openapi_document().at("paths");
  for (const Route& route : all_routes(context)) {
    const auto& operation = paths.at(route.path).at(lower(route.method));
    EXPECT_EQ(operation.contains("security"), route.needs_token)
        << route.method << " " << route.path;
  }
}

// The download route's file parameter lists exactly the files a job publishes.
TEST(OpenApi, ResultFileEnumIsThePublishedList) {
  const nlohmann::json& parameters =
      openapi_document().at("paths").at("/jobs/{jobID}/results/{file}").at("get").at("parameters");
  std::vector<std::string> documented, published;
  for (const auto& parameter : parameters)
    if (parameter.at("name") == "file") documented = parameter.at("schema").at("enum");
  for (const ResultFile& file : kResultFiles) published.emplace_back(file.name);
  EXPECT_EQ(documented, published);
}

}  // namespace
}  // namespace slopesph::service
