// The rules of the water table that involve more than one field (scenario_checks.h runs them):
// a line whose x increases, that spans the soil and lies nowhere above the ground surface, and
// saturated densities not below the densities above the line.
#pragma once

#include <vector>

#include <nlohmann/json.hpp>

#include "api/field_error.h"
#include "solver/scenario.h"

namespace slopesph::api {

void check_water_table(const Scenario& s, const nlohmann::json& walked,
                       std::vector<FieldError>& errors);

}  // namespace slopesph::api
