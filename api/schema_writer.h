// JSON Schema (draft 2020-12) of a document declared in field_spec.h, so the schema cannot drift
// from what the parser accepts. api/schema/scenario.schema.json is its output, checked by a test.
#pragma once

#include <nlohmann/json.hpp>

#include "api/field_spec.h"

namespace slopesph::api {

nlohmann::json write_schema(const spec::ObjectSpec& root, const std::string& id,
                            const std::string& title);

}  // namespace slopesph::api
