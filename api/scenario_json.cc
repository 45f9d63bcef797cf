// parse_scenario: walk (types, ranges, defaults) -> bind (SI Scenario) -> cross-field rules ->
// budgets. Each stage is driven by the declarations in scenario_fields*.cc.
#include "api/scenario_json.h"

#include "api/landmarks.h"
#include "api/material_checks.h"

#include <exception>

#include "api/document_walker.h"
#include "api/scenario_binder.h"
#include "api/scenario_checks.h"
#include "api/scenario_fields.h"
#include "api/schema_writer.h"

#ifndef SLOPESPH_SOURCE_DIR
#define SLOPESPH_SOURCE_DIR "."
#endif

namespace slopesph::api {

namespace {

using nlohmann::json;

void fill_default_monitors(Scenario& scenario, json& normalized) {
  json& output = normalized["output"];
  if (output.contains("monitors")) return;
  // A polygon whose vertices were rejected has none left: no crest to place a monitor at.
  const Geometry& geometry = scenario.geometry;
  if (geometry.type == Geometry::Type::polygon && geometry.vertices.size() < 3) return;
  const Monitor crest = default_crest_monitor(geometry);
  scenario.output.monitors = {crest};
  output["monitors"] = json::array(
      {{{"name", crest.name}, {"x_m", crest.position.x()}, {"y_m", crest.position.y()}}});
}

// The walker fills in every object's defaults, `material` among them; a document of several soils
// gives `materials` instead, so its normalized form must not gain a `material`, or it would be
// refused when read again (material_checks.h: one form or the other), as the service does with
// a job's normalized scenario and a checkpoint does on resume.
void drop_default_material(const json& document, json& normalized) {
  if (document.is_object() && document.contains("materials") && !document.contains("material"))
    normalized.erase("material");
}

std::map<std::string, std::string> read_tags(const json& normalized) {
  std::map<std::string, std::string> tags;
  const auto given = normalized.find("tags");
  if (given == normalized.end() || !given->is_object()) return tags;
  for (const auto& [key, value] : given->items())
    if (value.is_string()) tags[key] = value.get<std::string>();
  return tags;
}

}  // namespace

ParsedScenario parse_scenario(const json& document, const Limits& limits) {
  ParsedScenario parsed;
  try {
    parsed.normalized = walk_document(scenario_spec(), document, parsed.errors);
    check_material_forms(document, parsed.errors);
    drop_default_material(document, parsed.normalized);
    Scenario scenario;
    bind_document(scenario_spec(), parsed.normalized, scenario);
    fill_default_monitors(scenario, parsed.normalized);
    place_landmark_monitors(scenario, parsed.normalized, parsed.errors);
    check_consistency(scenario, parsed.normalized, parsed.errors);
    parsed.tags = read_tags(parsed.normalized);
    if (parsed.errors.empty()) parsed.estimate = check_budgets(scenario, limits, parsed.errors);
    if (parsed.errors.empty()) parsed.scenario = std::move(scenario);
  } catch (const std::exception& error) {
    // A gap in the declarations, never the user's fault: say so instead of crashing.
    parsed.scenario.reset();
    parsed.errors.push_back(
        {"", std::string("internal error while reading the scenario: ") + error.what()});
  }
  return parsed;
}

json errors_to_json(const std::vector<FieldError>& errors) {
  json list = json::array();
  for (const FieldError& e : errors)
    list.push_back({{"pointer", e.pointer}, {"message", e.message}});
  return list;
}

json estimate_to_json(const Estimate& e) {
  const long particles = e.soil_particles + e.boundary_particles;
  return {{"particles", particles},
          {"soil_particles", e.soil_particles},
          {"boundary_particles", e.boundary_particles},
          {"time_step_s", e.time_step},
          {"gravity_steps", e.gravity_steps},
          {"shaking_steps", e.shaking_steps},
          {"steps", e.gravity_steps + e.shaking_steps},
          {"memory_bytes", e.memory_bytes},
          {"memory_mib", e.memory_bytes / (1024.0 * 1024.0)},
          {"wall_time_s", e.wall_time_s}};
}

std::string scenario_schema_path() {
  return std::string(SLOPESPH_SOURCE_DIR) + "/api/schema/scenario.schema.json";
}

const json& scenario_schema() {
  // Written from the declarations, so the binary needs no file at run time; the copy in the
  // source tree (scenario_schema_path) is checked against it by tests/api.
  static const json schema =
      write_schema(scenario_spec(), "urn:slopesph:scenario:1", "SlopeSPH scenario");
  return schema;
}

}  // namespace slopesph::api
