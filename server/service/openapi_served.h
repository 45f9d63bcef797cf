// The OpenAPI document as GET /api serves it: server/service/openapi.json completed at run time
// from what the code itself declares, so that the two cannot drift.
#pragma once

#include <nlohmann/json.hpp>

namespace slopesph::service {

struct ServiceContext;

// openapi_document() with components/schemas/scenario taken from the scenario contract and each
// operation's security from the route table and the token configuration of `context`.
nlohmann::json served_openapi_document(ServiceContext& context);

// A JSON Schema (draft 2020-12, as api/schema_writer.h writes it) as an OpenAPI 3.0 Schema Object.
nlohmann::json openapi30_schema(const nlohmann::json& json_schema);

}  // namespace slopesph::service
