// The rules of the side boundaries that involve the geometry (scenario_checks.h runs them):
// periodic sides need the same soil column at both sides, free-field sides need vertical sides
// standing on the base. Roller walls take any outline.
#pragma once

#include <vector>

#include <nlohmann/json.hpp>

#include "api/field_error.h"
#include "solver/scenario.h"

namespace slopesph::api {

void check_side_boundary(const Scenario& s, const nlohmann::json& walked,
                         std::vector<FieldError>& errors);

}  // namespace slopesph::api
