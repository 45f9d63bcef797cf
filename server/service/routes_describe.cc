// What the service is: landing page, conformance, the OpenAPI document, the process and its
// inputs (the scenario document of api/, with its JSON Schema).
#include "api/scenario_json.h"  // before httplib.h: it brings in Eigen (see README)
#include "server/service/http_routes.h"
#include "server/service/openapi_served.h"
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

// Every href starts with `base` (link_base()), so that a client can follow it as it is.
nlohmann::json landing_page(const std::string& base) {
  return {
      {"title", "SlopeSPH"},
      {"description",
       "Earthquake-induced slope failure simulated with SPH (2D plane strain), as OGC API - "
       "Processes jobs"},
      {"links",
       {link(base + "/", "self", "application/json", "this document"),
        link(base + "/api", "service-desc", "application/vnd.oai.openapi+json;version=3.0",
             "the API definition"),
        link(base + "/conformance", std::string(kOgcRel) + "conformance", "application/json",
             "conformance classes"),
        link(base + "/processes", std::string(kOgcRel) + "processes", "application/json",
             "the processes"),
        link(base + "/jobs", std::string(kOgcRel) + "job-list", "application/json", "the jobs")}}};
}

nlohmann::json conformance() {
  nlohmann::json classes = nlohmann::json::array();
  for (const char* name : {"core", "json", "job-list", "dismiss", "oas30"}) {
    classes.push_back(std::string(kOgcConf) + name);
  }
  return {{"conformsTo", classes}};
}

nlohmann::json process_summary(const std::string& base) {
  return {{"id", kProcessId},
          {"version", SLOPESPH_VERSION},
          {"title", "Earthquake-induced slope failure (SPH)"},
          {"description",
           "Gravity loading then base shaking of a 2D slope; writes particle frames (HDF5 + "
           "XDMF) and an engineering summary (JSON)."},
          {"jobControlOptions", {"async-execute", "dismiss"}},
          {"outputTransmission", {"reference"}},
          {"links",
           {link(base + "/processes/slope-sph", "self", "application/json", "the description")}}};
}

// One OGC input per top-level key of the scenario document, each pointing into its JSON Schema
// (draft 2020-12 is not an OpenAPI 3.0 schema object, so it is referenced, not inlined).
nlohmann::json process_inputs(const nlohmann::json& schema, const std::string& base) {
  const std::string schema_url = base + kScenarioSchemaPath;
  nlohmann::json inputs = nlohmann::json::object();
  const auto properties = schema.find("properties");
  if (properties == schema.end() || !properties->is_object()) {
    inputs["scenario"] = {{"title", "scenario"}, {"schema", {{"$ref", schema_url}}}};
    return inputs;
  }
  const nlohmann::json required = schema.value("required", nlohmann::json::array());
  for (const auto& [key, property] : properties->items()) {
    const bool is_required = std::find(required.begin(), required.end(), key) != required.end();
    nlohmann::json input = {{"title", key},
                            {"minOccurs", is_required ? 1 : 0},
                            {"maxOccurs", 1},
                            {"schema", {{"$ref", schema_url + "#/properties/" + key}}}};
    if (property.is_object() && property.contains("description") &&
        property["description"].is_string()) {
      input["description"] = property["description"];
    }
    inputs[key] = input;
  }
  return inputs;
}

nlohmann::json process_description(const nlohmann::json& schema, const std::string& base) {
  nlohmann::json description = process_summary(base);
  description["inputs"] = process_inputs(schema, base);
  const auto file_output = [](const char* title, const char* media_type) {
    return nlohmann::json{{"title", title},
                          {"schema", {{"type", "string"}, {"contentMediaType", media_type}}}};
  };
  description["outputs"] = nlohmann::json::object();
  for (const ResultFile& file : kResultFiles)
    description["outputs"][file.name] = file_output(file.title, file.media_type);
  description["scenario_schema"] = schema;
  description["links"].push_back(link(base + "/processes/slope-sph/execution",
                                      std::string(kOgcRel) + "execute", "application/json",
                                      "execute: POST {\"inputs\": <scenario>}"));
  description["links"].push_back(link(base + kScenarioSchemaPath, "describedby",
                                      "application/schema+json", "scenario schema"));
  return description;
}

nlohmann::json process_list(const std::string& base) {
  return {{"processes", {process_summary(base)}},
          {"links", {link(base + "/processes", "self", "application/json")}}};
}

RouteHandler send_linked(nlohmann::json (*make)(const std::string& base)) {
  return [make](const httplib::Request& request, httplib::Response& response, const RouteInput&) {
    send_json(response, 200, make(link_base(request)));
  };
}

}  // namespace

std::vector<Route> description_routes(ServiceContext& context) {
  ServiceContext* c = &context;
  std::vector<Route> routes;
  routes.push_back({"GET", "/", false, send_linked(landing_page)});
  routes.push_back({"GET", "/conformance", false,
                    [](const httplib::Request&, httplib::Response& response, const RouteInput&) {
                      send_json(response, 200, conformance());
                    }});
  routes.push_back({"GET", "/api", false,
                    [c](const httplib::Request&, httplib::Response& response, const RouteInput&) {
                      send_json(response, 200, served_openapi_document(*c),
                                "application/vnd.oai.openapi+json;version=3.0");
                    }});
  routes.push_back({"GET", "/processes", false, send_linked(process_list)});
  routes.push_back(
      {"GET", "/processes/{processID}", false,
       [c](const httplib::Request& request, httplib::Response& response, const RouteInput& input) {
         if (input.path[0] != kProcessId) throw ProblemError(no_such_process());
         send_json(response, 200, process_description(c->contract.schema(), link_base(request)));
       }});
  routes.push_back({"GET", kScenarioSchemaPath, false,
                    [c](const httplib::Request&, httplib::Response& response, const RouteInput&) {
                      send_json(response, 200, c->contract.schema(), "application/schema+json");
                    }});
  return routes;
}

}  // namespace slopesph::service
