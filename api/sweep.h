// A sweep document: one base scenario and the values some of its fields take, expanded into the
// member scenarios (the full grid, or paired lists). The service's POST /sweeps and
// `slopesph sweep` both read it here, so a document means the same to both.
//   {"scenario": {...}, "vary": {"/geometry/angle_deg": [40, 45], ...},
//    "combine": "grid" | "zip", "name": "...", "tags": {"key": "value"}, "subscriber": {...}}
// ("subscriber", the callbacks of every member, is the service's to read: it is only allowed here.)
// The keys of "vary" are JSON Pointers (RFC 6901) into the scenario; the members are validated
// by the caller's scenario parser, every error listed once with the members it concerns.
#pragma once

#include <cstddef>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/field_error.h"
#include "api/scenario_json.h"

namespace slopesph::api {

struct SweepLimits {
  std::size_t max_members = 500;
};

// One varied field: where in the scenario, and its values in the document's order.
struct VariedField {
  std::string pointer;  // into the scenario, e.g. "/geometry/angle_deg"
  std::vector<nlohmann::json> values;
};

struct SweepMember {
  int index = 0;               // 0-based, in expansion order (the last varied field fastest)
  nlohmann::json varied;       // {pointer: value}, one entry per varied field
  nlohmann::json scenario;     // the base scenario with the varied values and the sweep's tags
  std::map<std::string, std::size_t> picks;  // pointer -> the index of its value in the list
};

struct ParsedSweep {
  std::vector<FieldError> errors;  // of the sweep document itself; members are not made then
  std::string name;                // the sweep's, else the scenario's, else ""
  std::string combine = "grid";
  std::vector<VariedField> varied;  // in the order the document wrote them
  std::map<std::string, std::string> tags;
  std::vector<SweepMember> members;
};

// Reads and expands a sweep document. `vary_order`: the keys of "vary" as the text wrote them
// (nlohmann::json sorts an object's keys; vary_order_of reads them), which sets the members'
// order, the last fastest; keys it lacks come after, sorted. Never throws for bad input.
ParsedSweep parse_sweep(const nlohmann::json& document, const SweepLimits& limits,
                        const std::vector<std::string>& vary_order = {});
// The keys of the document's "vary" object in the order of `text`; empty when it has none.
std::vector<std::string> vary_order_of(const std::string& text);

// A problem of one or more members, at a pointer into the sweep document: under /vary when it is
// a varied value's, under /scenario otherwise.
struct MemberError {
  std::string pointer;
  std::string message;
  std::vector<int> members;  // the members it was found in, ascending
};

// Validates every member with `parse` (api::parse_scenario, or a test's stand-in); an error found
// in several members is listed once. Empty when every member is valid; `parsed[i]` is member i's.
using ScenarioParser = std::function<ParsedScenario(const nlohmann::json&)>;
std::vector<MemberError> validate_members(const ParsedSweep& sweep, const ScenarioParser& parse,
                                          std::vector<ParsedScenario>& parsed);

// [{"pointer": ..., "message": ..., "members": [...]}, ...]
nlohmann::json member_errors_to_json(const std::vector<MemberError>& errors);

// "/a~1b" for the key "a/b" (RFC 6901 escaping of one reference token).
std::string pointer_token(const std::string& key);

}  // namespace slopesph::api
