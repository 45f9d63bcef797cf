#include "server/service/openapi_served.h"

#include <cctype>

#include "server/service/http_routes.h"
#include "server/service/service_context.h"

namespace slopesph::service {
namespace {

std::string lower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

// Draft 2020-12 writes an exclusive bound as its value; OpenAPI 3.0 as the bound plus a flag.
void convert_exclusive_bound(nlohmann::json& schema, const char* exclusive_key,
                             const char* bound_key) {
  const auto bound = schema.find(exclusive_key);
  if (bound == schema.end() || !bound->is_number()) return;
  schema[bound_key] = *bound;
  schema[exclusive_key] = true;
}

// Recurses only where a value is a schema: "properties" may name a key "const", and "default"
// or "enum" values are data.
void convert_subschemas(nlohmann::json& schema) {
  for (const char* key : {"items", "additionalProperties", "not"}) {
    const auto sub = schema.find(key);
    if (sub != schema.end() && sub->is_object()) *sub = openapi30_schema(*sub);
  }
  for (const char* key : {"oneOf", "anyOf", "allOf"}) {
    const auto list = schema.find(key);
    if (list == schema.end()) continue;
    for (auto& sub : *list) sub = openapi30_schema(sub);
  }
  const auto properties = schema.find("properties");
  if (properties == schema.end()) return;
  for (auto& [name, sub] : properties->items()) sub = openapi30_schema(sub);
}

// Only routes that check a token declare one: without --token-file none does (and the scheme
// goes too), and /metrics not with --public-metrics.
void set_security(nlohmann::json& document, ServiceContext& context) {
  const nlohmann::json bearer = nlohmann::json::array({{{"bearer", nlohmann::json::array()}}});
  for (const Route& route : all_routes(context)) {
    const bool token_checked = route.needs_token && context.tokens.enabled();
    document["paths"].at(route.path).at(lower(route.method))["security"] =
        token_checked ? bearer : nlohmann::json::array();
  }
  if (!context.tokens.enabled()) document["components"].erase("securitySchemes");
}

}  // namespace

nlohmann::json openapi30_schema(const nlohmann::json& json_schema) {
  if (!json_schema.is_object()) return json_schema;
  nlohmann::json schema = json_schema;
  // Identity keywords, and propertyNames, which 3.0 lacks: the parser checks key names and
  // /schemas/scenario.json states the rule.
  for (const char* key : {"$schema", "$id", "propertyNames"}) schema.erase(key);
  if (const auto value = schema.find("const"); value != schema.end()) {
    schema["enum"] = nlohmann::json::array({*value});
    schema.erase("const");
  }
  convert_exclusive_bound(schema, "exclusiveMinimum", "minimum");
  convert_exclusive_bound(schema, "exclusiveMaximum", "maximum");
  convert_subschemas(schema);
  return schema;
}

nlohmann::json served_openapi_document(ServiceContext& context) {
  nlohmann::json document = openapi_document();
  document["components"]["schemas"]["scenario"] = openapi30_schema(context.contract.schema());
  set_security(document, context);
  return document;
}

}  // namespace slopesph::service
