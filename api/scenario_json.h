// The scenario document (JSON) <-> the typed SI Scenario. The only place where JSON becomes physics
// input. Every error is reported at once, each with a JSON Pointer (RFC 6901) into the document.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/field_error.h"  // FieldError
#include "solver/scenario.h"
#include "solver/simulation.h"

namespace slopesph::api {

// Budgets a scenario must fit (configurable by the CLI and the service).
struct Limits {
  long max_particles = 2'000'000;
  long max_steps = 20'000'000;  // gravity + shaking
};

struct ParsedScenario {
  std::optional<Scenario> scenario;         // set when errors is empty
  std::vector<FieldError> errors;           // every problem found, in document order
  nlohmann::json normalized;                // the document with every default filled in
  std::map<std::string, std::string> tags;  // optional top-level "tags"
  Estimate estimate;                        // cost estimate (valid when scenario is set)
};

// Parses and validates a scenario document. Never throws for bad input.
ParsedScenario parse_scenario(const nlohmann::json& document, const Limits& limits = {});

// Error list as JSON: [{"pointer": ..., "message": ...}, ...].
nlohmann::json errors_to_json(const std::vector<FieldError>& errors);

// Estimate as JSON (particles, time step, steps, memory, rough wall time), unit-suffixed keys.
nlohmann::json estimate_to_json(const Estimate& estimate);

// Path of the JSON Schema (draft 2020-12) of the scenario document, as installed in the source
// tree.
std::string scenario_schema_path();
// The schema itself, as JSON (embedded at build time or read from scenario_schema_path()).
const nlohmann::json& scenario_schema();

}  // namespace slopesph::api
