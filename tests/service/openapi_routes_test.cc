// The OpenAPI document served at /api describes exactly the routes the server answers, with the
// security each one checks, and the scenario schema of the contract.
#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <set>
#include <utility>

#include "api/scenario_json.h"
#include "server/service/http_routes.h"
#include "server/service/openapi_served.h"
#include "server/service/result_files.h"
#include "server/service/service_context.h"
#include "tests/service/fake_service.h"

namespace slopesph::service {
namespace {

using Operation = std::pair<std::string, std::string>;  // path template, lower-case method

const nlohmann::json kBearer = nlohmann::json::parse(R"([{"bearer": []}])");
const nlohmann::json kNoSecurity = nlohmann::json::array();
const char* const kScenarioRef = "#/components/schemas/scenario";

std::string lower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

const nlohmann::json& operation_of(const nlohmann::json& document, const Route& route) {
  return document.at("paths").at(route.path).at(lower(route.method));
}

bool has_client_error_response(const nlohmann::json& operation) {
  for (const auto& [status, response] : operation.at("responses").items()) {
    if (status.starts_with('4')) return true;
  }
  return false;
}

// Calls `visit` on every object inside `node` (itself included).
void for_each_object(const nlohmann::json& node,
                     const std::function<void(const nlohmann::json&)>& visit) {
  if (node.is_object()) visit(node);
  if (!node.is_structured()) return;
  for (const auto& child : node) for_each_object(child, visit);
}

std::set<std::string> references_in(const nlohmann::json& node) {
  std::set<std::string> references;
  for_each_object(node, [&](const nlohmann::json& object) {
    if (object.contains("$ref")) references.insert(object.at("$ref").get<std::string>());
  });
  return references;
}

// The references of `node` and, through the components they name, theirs: what a client's
// validator follows (the sweep request refers to the scenario through its own schema).
std::set<std::string> references_reached(const nlohmann::json& document, const nlohmann::json& node) {
  std::set<std::string> reached;
  const std::set<std::string> direct = references_in(node);
  std::vector<std::string> pending(direct.begin(), direct.end());
  while (!pending.empty()) {
    const std::string reference = pending.back();
    pending.pop_back();
    if (!reached.insert(reference).second || !reference.starts_with("#/")) continue;
    const nlohmann::json::json_pointer target(reference.substr(1));
    if (!document.contains(target)) continue;
    for (const std::string& next : references_in(document.at(target))) pending.push_back(next);
  }
  return reached;
}

void enable_tokens(ServiceContext& context, const std::filesystem::path& directory) {
  const auto file = directory / "tokens";
  std::ofstream(file) << "alice 0123456789abcdef\n";
  context.tokens = TokenTable::load(file);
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
      EXPECT_TRUE(has_client_error_response(operation)) << method << " " << path;
    }
  }
  EXPECT_EQ(served, documented);
}

// openapi.json states the default configuration: --token-file without --public-metrics.
TEST(OpenApi, EachOperationDeclaresTheSecurityItsRouteChecks) {
  testing::FakeService service("openapi");
  for (const Route& route : all_routes(service.context)) {
    EXPECT_EQ(operation_of(openapi_document(), route).at("security"),
              route.needs_token ? kBearer : kNoSecurity)
        << route.method << " " << route.path;
  }
}

TEST(OpenApi, ServedSecurityFollowsTheTokenConfiguration) {
  testing::FakeService service("openapi");
  ServiceContext& context = service.context;
  const nlohmann::json without_tokens = served_openapi_document(context);
  for (const Route& route : all_routes(context)) {
    EXPECT_EQ(operation_of(without_tokens, route).at("security"), kNoSecurity) << route.path;
  }
  EXPECT_FALSE(without_tokens.at("components").contains("securitySchemes"));

  enable_tokens(context, service.directory);
  context.config.public_metrics = true;
  const nlohmann::json with_tokens = served_openapi_document(context);
  for (const Route& route : all_routes(context)) {
    EXPECT_EQ(operation_of(with_tokens, route).at("security"),
              route.needs_token ? kBearer : kNoSecurity)
        << route.method << " " << route.path;
  }
  EXPECT_EQ(with_tokens.at("paths").at("/metrics").at("get").at("security"), kNoSecurity);
  EXPECT_EQ(with_tokens.at("paths").at("/jobs").at("get").at("security"), kBearer);
  EXPECT_TRUE(with_tokens.at("components").at("securitySchemes").contains("bearer"));
}

// Every body the service reads is a scenario document (bare or as OGC inputs).
TEST(OpenApi, RequestBodiesReferToTheContractSchema) {
  testing::FakeService service("openapi");
  ServiceContext& context = service.context;
  const nlohmann::json served = served_openapi_document(context);
  for (const Route& route : all_routes(context)) {
    if (route.method != "POST") continue;
    EXPECT_TRUE(references_reached(served, operation_of(served, route).at("requestBody"))
                    .contains(kScenarioRef))
        << route.path;
  }
  EXPECT_EQ(served.at(nlohmann::json::json_pointer(std::string(kScenarioRef).substr(1))),
            openapi30_schema(context.contract.schema()));
}

TEST(OpenApi, EveryLocalReferenceResolves) {
  testing::FakeService service("openapi");
  for (const nlohmann::json& document :
       {openapi_document(), served_openapi_document(service.context)}) {
    for (const std::string& reference : references_in(document)) {
      ASSERT_TRUE(reference.starts_with("#/")) << reference;
      EXPECT_TRUE(document.contains(nlohmann::json::json_pointer(reference.substr(1))))
          << reference;
    }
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

TEST(OpenApi30Schema, SpellsWhatDraft2020Spells) {
  const nlohmann::json converted = openapi30_schema(nlohmann::json::parse(R"({
      "$schema": "https://json-schema.org/draft/2020-12/schema", "$id": "urn:example",
      "type": "object", "propertyNames": {"pattern": "^[a-z]+$"}, "default": {"const": 1},
      "properties": {
        "const": {"const": "slope"},
        "speed_m_per_s": {"type": "number", "exclusiveMinimum": 0},
        "points": {"type": "array", "items": {"type": "number", "exclusiveMaximum": 1}}},
      "oneOf": [{"required": ["const"]}]})"));
  EXPECT_EQ(converted, nlohmann::json::parse(R"({
      "type": "object", "default": {"const": 1},
      "properties": {
        "const": {"enum": ["slope"]},
        "speed_m_per_s": {"type": "number", "minimum": 0, "exclusiveMinimum": true},
        "points": {"type": "array",
                   "items": {"type": "number", "maximum": 1, "exclusiveMaximum": true}}},
      "oneOf": [{"required": ["const"]}]})"));
}

// Every keyword of an OpenAPI 3.0.3 Schema Object (extensions aside), each between blanks.
const std::string kSchemaObjectKeywords =
    " title multipleOf maximum exclusiveMaximum minimum exclusiveMinimum maxLength minLength"
    " pattern maxItems minItems uniqueItems maxProperties minProperties required enum type allOf"
    " oneOf anyOf not items properties additionalProperties description format default nullable"
    " discriminator readOnly writeOnly xml externalDocs example deprecated ";

void expect_schema_object(const nlohmann::json& schema, const std::string& where) {
  if (!schema.is_object()) return;
  for (const auto& [key, value] : schema.items()) {
    EXPECT_NE(kSchemaObjectKeywords.find(" " + key + " "), std::string::npos)
        << where << "/" << key;
  }
  for (const char* key : {"items", "additionalProperties", "not"}) {
    if (schema.contains(key)) expect_schema_object(schema.at(key), where + "/" + key);
  }
  for (const char* key : {"oneOf", "anyOf", "allOf"}) {
    if (!schema.contains(key)) continue;
    for (const auto& sub : schema.at(key)) expect_schema_object(sub, where + "/" + key);
  }
  if (!schema.contains("properties")) return;
  for (const auto& [name, sub] : schema.at("properties").items()) {
    expect_schema_object(sub, where + "/properties/" + name);
  }
}

// What redocly's struct rule checks, for the real contract's schema, without the network.
TEST(OpenApi30Schema, TheScenarioSchemaBecomesASchemaObject) {
  expect_schema_object(openapi30_schema(api::scenario_schema()), "#");
}

}  // namespace
}  // namespace slopesph::service
