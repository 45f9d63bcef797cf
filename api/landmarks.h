// Named points of a geometry, so that a monitor list serves slopes of any size
// (output.monitors[].landmark): placed once the geometry is bound.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/field_error.h"
#include "solver/scenario.h"

namespace slopesph::api {

// crest, crest_edge, toe, mid_face, foundation_below_toe.
std::vector<std::string> landmark_names();

// The point (m), or nullopt when the geometry has no such landmark: a polygon has crest and
// crest_edge only (its highest vertex), the rest need a slope's face.
std::optional<Vec2> landmark_position(const Geometry& geometry, const std::string& name);

// Each monitor of `walked` that names a landmark gets its position (landmark + offset_m, the
// offset already bound); one that the geometry lacks is an error at its /landmark.
void place_landmark_monitors(Scenario& scenario, const nlohmann::json& walked,
                             std::vector<FieldError>& errors);

}  // namespace slopesph::api
