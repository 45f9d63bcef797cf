// The rules of the soils that involve more than one field: strength drop and dilation of each
// material, and how `materials` and `material_zones` fit together (scenario_checks.h runs them).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/field_error.h"
#include "solver/scenario.h"

namespace slopesph::api {

// Residual strength not above peak; the fields under `pointer` ("/material", "/materials/2").
void check_strength_drop(const Material& m, const std::string& pointer,
                         std::vector<FieldError>& errors);
// Dilation not above the friction angles (a dilation above friction creates energy).
void check_dilation(const Material& m, const std::string& pointer, std::vector<FieldError>& errors);

// `materials` and its zones: unique names, each material's strength drop and dilation, zones that
// name a listed material, increasing elevation ranges and simple polygons. Nothing to do when the
// document gives `material` alone.
void check_material_list(const Scenario& s, const nlohmann::json& walked,
                         std::vector<FieldError>& errors);

// Against the document as written: `material` and `materials` together, or `material_zones`
// without `materials`.
void check_material_forms(const nlohmann::json& document, std::vector<FieldError>& errors);

}  // namespace slopesph::api
