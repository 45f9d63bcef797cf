// Rules that involve more than one field (strength drop, dilation, ramps, monitors inside the
// soil, ...) and the budgets, checked on the bound Scenario. The per-field rules live in the
// declarations (scenario_fields*.cc).
#pragma once

#include <vector>

#include <nlohmann/json.hpp>

#include "api/field_error.h"
#include "solver/scenario.h"
#include "solver/simulation.h"

namespace slopesph::api {

struct Limits;

// Each rule runs only when none of the fields it reads has an error already, so one mistake is
// reported once. `walked` is the document with defaults (document units).
void check_consistency(const Scenario& scenario, const nlohmann::json& walked,
                       std::vector<FieldError>& errors);

// Particle count and time steps against the limits, with the estimate in the message. Call it only
// on a scenario free of errors. Returns the estimate (zero when the model is too large to count).
Estimate check_budgets(const Scenario& scenario, const Limits& limits,
                       std::vector<FieldError>& errors);

// The default monitor: "crest" at the crest edge of a slope, the highest vertex of a polygon.
Monitor default_crest_monitor(const Geometry& geometry);

}  // namespace slopesph::api
