// Validation and defaults, driven by the declarations of field_spec.h: wrong types, missing
// required keys, unknown keys, out-of-range values, list sizes and patterns, all reported at once.
#pragma once

#include <vector>

#include <nlohmann/json.hpp>

#include "api/field_error.h"
#include "api/field_spec.h"

namespace slopesph::api {

// Returns `document` with every default filled in, in document units, and appends every problem
// to `errors` in declaration order. Where a value is wrong its default (or nothing) takes its
// place, so the result always binds to a Scenario without surprises, even when errors is not empty.
nlohmann::json walk_document(const spec::ObjectSpec& spec, const nlohmann::json& document,
                             std::vector<FieldError>& errors);

}  // namespace slopesph::api
