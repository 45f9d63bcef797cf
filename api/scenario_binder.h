// Writes a walked document (document_walker.h) into a typed Scenario: every value converted to SI
// by its field's unit, then handed to the field's sink (field_spec.h).
#pragma once

#include <nlohmann/json.hpp>

#include "api/field_spec.h"
#include "solver/scenario.h"

namespace slopesph::api {

void bind_document(const spec::ObjectSpec& spec, const nlohmann::json& walked, Scenario& scenario);

// The same object with every value in SI (numbers and lists scaled by their unit).
nlohmann::json to_si(const spec::ObjectSpec& spec, const nlohmann::json& object);

}  // namespace slopesph::api
