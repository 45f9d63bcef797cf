// What the service is: landing page, conformance, the OpenAPI document, the process and its
// inputs (the scenario document of api/, with its JSON Schema).
#include "api/scenario_json.h"  // before httplib.h: it brings in Eigen (see README)
#include "server/service/http_routes.h"
#include "server/service/problem.h"
#include "server/service/result_files.h"
#include "server/service/service_context.h"
#include "server/service/status_document.h"

#include <httplib.h>

#include <algorithm>

namespace slopesph::service {
namespace {

const char* const kOgcRel = "http://www.opengis.net/def/rel/ogc/1.0/";
const char* const kOgcConf = "http://www.opengis.net/spec/ogcapi-processes-1/1.0/conf/";
const char* const kScenarioSchemaPath = "/schemas/scenario.json";

nlohmann::json landing_page() {
  return {
      {"title", "SlopeSPH"},
      {"description",
       "Earthquake-induced slope failure simulated with SPH (2D plane strain), as OGC API - "
       "Processes jobs"},
      {"links",
       {link("/", "self", "application/json", "this document"),
        link("/api", "service-desc", "application/vnd.oai.openapi+json;version=3.0",
             "the API definition"),
        link("/conformance", std::string(kOgcRel) + "conformance", "application/json",
             "conformance classes"),
        link("/processes", std::string(kOgcRel) + "processes", "application/json", "the processes"),
        link("/jobs", std::string(kOgcRel) + "job-list", "application/json", "the jobs")}}};
}

nlohmann::json conformance() {
  nlohmann::json classes = nlohmann::json::array();
  for (const char* name : {"core", "json", "job-list", "dismiss", "oas30"}) {
    classes.push_back(std::string(kOgcConf) + name);
  }
  return {{"conformsTo", classes}};
}

nlohmann::json process_summary() {
  return {{"id", kProcessId},
          {"version", SLOPESPH_VERSION},
          {"title", "Earthquake-induced slope failure (SPH)"},
          {"description",
           "Gravity loading then base shaking of a 2D slope; writes particle frames (HDF5 + "
           "XDMF) and an engineering summary (JSON)."},
          {"jobControlOptions", {"async-execute", "dismiss"}},
          {"outputTransmission", {"reference"}},
          {"links", {link("/processes/slope-sph", "self", "application/json", "the description")}}};
}

// One OGC input per top-level key of the scenario document, each pointing into its JSON Schema
// (draft 2020-12 is not an OpenAPI 3.0 schema object, so it is referenced, not inlined).
nlohmann::json process_inputs(const nlohmann::json& schema) {
  nlohmann::json inputs = nlohmann::json::object();
  const auto properties = schema.find("properties");
  if (properties == schema.end() || !properties->is_object()) {
    inputs["scenario"] = {{"title", "scenario"}, {"schema", {{"$ref", kScenarioSchemaPath}}}};
    return inputs;
  }
  const nlohmann::json required = schema.value("required", nlohmann::json::array());
  for (const auto& [key, property] : properties->items()) {
    const bool is_required = std::find(required.begin(), required.end(), key) != required.end();
    nlohmann::json input = {
        {"title", key},
        {"minOccurs", is_required ? 1 : 0},
        {"maxOccurs", 1},
        {"schema", {{"$ref", std::string(kScenarioSchemaPath) + "#/properties/" + key}}}};
    if (property.is_object() && property.contains("description") &&
        property["description"].is_string()) {
      input["description"] = property["description"];
    }
    inputs[key] = input;
  }
  return inputs;
}

nlohmann::json process_description(const nlohmann::json& schema) {
  nlohmann::json description = process_summary();
  description["inputs"] = process_inputs(schema);
  const auto file_output = [](const char* title, const char* media_type) {
    return nlohmann::json{{"title", title},
                          {"schema", {{"type", "string"}, {"contentMediaType", media_type}}}};
  };
  description["outputs"] = nlohmann::json::object();
  for (const ResultFile& file : kResultFiles)
    description["outputs"][file.name] = file_output(file.title, file.media_type);
  description["scenario_schema"] = schema;
  description["links"].push_back(link("/processes/slope-sph/execution",
                                      std::string(kOgcRel) + "execute", "application/json",
                                      "execute: POST {\"inputs\": <scenario>}"));
  description["links"].push_back(
      link(kScenarioSchemaPath, "describedby", "application/schema+json", "scenario schema"));
  return description;
}

RouteHandler send_fixed(nlohmann::json (*make)(), const char* content_type = "application/json") {
  return
      [make, content_type](const httplib::Request&, httplib::Response& response,
                           const RouteInput&) { send_json(response, 200, make(), content_type); };
}

}  // namespace

std::vector<Route> description_routes(ServiceContext& context) {
  ServiceContext* c = &context;
  std::vector<Route> routes;
  routes.push_back({"GET", "/", false, send_fixed(landing_page)});
  routes.push_back({"GET", "/conformance", false, send_fixed(conformance)});
  routes.push_back({"GET", "/api", false,
                    [](const httplib::Request&, httplib::Response& response, const RouteInput&) {
                      send_json(response, 200, openapi_document(),
                                "application/vnd.oai.openapi+json;version=3.0");
                    }});
  routes.push_back({"GET", "/processes", false,
                    [](const httplib::Request&, httplib::Response& response, const RouteInput&) {
                      send_json(response, 200,
                                {{"processes", {process_summary()}},
                                 {"links", {link("/processes", "self", "application/json")}}});
                    }});
  routes.push_back(
      {"GET", "/processes/{processID}", false,
       [c](const httplib::Request&, httplib::Response& response, const RouteInput& input) {
         if (input.path[0] != kProcessId) throw ProblemError(no_such_process());
         send_json(response, 200, process_description(c->contract.schema()));
       }});
  routes.push_back({"GET", kScenarioSchemaPath, false,
                    [c](const httplib::Request&, httplib::Response& response, const RouteInput&) {
                      send_json(response, 200, c->contract.schema(), "application/schema+json");
                    }});
  return routes;
}

}  // namespace slopesph::service
