#include "api/sweep.h"

#include <algorithm>
#include <utility>

#include "api/key_suggestion.h"

namespace slopesph::api {
namespace {

using json = nlohmann::json;

// "subscriber" is the service's (its callbacks, for every member); read there, not here.
const std::vector<std::string> kSweepKeys = {"scenario", "vary", "combine", "name", "tags",
                                             "subscriber"};
constexpr std::size_t kMaxVariedFields = 16;

void check_keys(const json& document, std::vector<FieldError>& errors) {
  for (const auto& [key, value] : document.items()) {
    if (std::find(kSweepKeys.begin(), kSweepKeys.end(), key) != kSweepKeys.end()) continue;
    std::string message = "unknown key";
    if (const auto near = suggest_key(key, kSweepKeys)) message += "; did you mean '" + *near + "'?";
    errors.push_back({pointer_token(key), message + " (a sweep has: scenario, vary, combine, name, "
                                                    "tags, subscriber)"});
  }
}

// The pointer's parent exists in the scenario and can take the value: an object (any key) or an
// array (an index within it). "" when it can, else why not.
std::string unreachable(const json& scenario, const std::string& pointer) {
  json::json_pointer path;
  try {
    path = json::json_pointer(pointer);
  } catch (const json::exception&) {
    return "is not a JSON Pointer (RFC 6901: \"/key/key\", ~0 for ~ and ~1 for /)";
  }
  if (path.empty()) return "names the whole scenario; name a field in it, e.g. \"/geometry/angle_deg\"";
  const json::json_pointer parent = path.parent_pointer();
  if (!scenario.contains(parent)) {
    return "names a field under " + parent.to_string() + ", which the scenario does not have";
  }
  const json& container = scenario.at(parent);
  if (container.is_object()) return "";
  if (container.is_array()) {
    const std::string& token = path.back();
    const bool index = !token.empty() &&
                       std::all_of(token.begin(), token.end(), [](char c) { return c >= '0' && c <= '9'; });
    if (index && token.size() < 10 && std::stoul(token) < container.size()) return "";
    return "names element " + token + " of " + parent.to_string() + ", which has " +
           std::to_string(container.size()) + " elements";
  }
  return "names a field under " + parent.to_string() + ", which is a single value";
}

// A pointer under another varied pointer would be overwritten by it (or overwrite part of it):
// the member would record a value its scenario does not have.
void check_nesting(ParsedSweep& sweep) {
  for (const VariedField& outer : sweep.varied) {
    for (const VariedField& inner : sweep.varied) {
      if (inner.pointer.size() > outer.pointer.size() &&
          inner.pointer.compare(0, outer.pointer.size(), outer.pointer) == 0 &&
          inner.pointer[outer.pointer.size()] == '/') {
        sweep.errors.push_back({"/vary" + pointer_token(inner.pointer),
                                "lies inside " + outer.pointer +
                                    ", which is varied too: vary one or the other"});
      }
    }
  }
}

// Puts the fields in the order the document wrote them.
void order_fields(ParsedSweep& sweep, const std::vector<std::string>& vary_order) {
  const auto rank = [&](const VariedField& field) {
    return std::find(vary_order.begin(), vary_order.end(), field.pointer) - vary_order.begin();
  };
  std::stable_sort(sweep.varied.begin(), sweep.varied.end(),
                   [&](const VariedField& a, const VariedField& b) { return rank(a) < rank(b); });
}

void read_varied(const json& vary, const json& scenario, ParsedSweep& sweep) {
  if (!vary.is_object() || vary.empty()) {
    sweep.errors.push_back({"/vary", "required: an object {\"/pointer/into/scenario\": [values]}"});
    return;
  }
  if (vary.size() > kMaxVariedFields) {
    sweep.errors.push_back({"/vary", "at most " + std::to_string(kMaxVariedFields) +
                                         " varied fields, got " + std::to_string(vary.size())});
    return;
  }
  for (const auto& [pointer, values] : vary.items()) {
    const std::string at = "/vary" + pointer_token(pointer);
    if (const std::string why = scenario.is_object() ? unreachable(scenario, pointer) : "";
        !why.empty()) {
      sweep.errors.push_back({at, "the key " + why});
    } else if (!values.is_array() || values.empty()) {
      sweep.errors.push_back({at, "must be a non-empty list of the values the field takes"});
    } else {
      sweep.varied.push_back({pointer, std::vector<json>(values.begin(), values.end())});
    }
  }
  check_nesting(sweep);
}

void read_options(const json& document, ParsedSweep& sweep) {
  if (const auto combine = document.find("combine"); combine != document.end()) {
    if (*combine == "grid" || *combine == "zip") {
      sweep.combine = combine->get<std::string>();
    } else {
      sweep.errors.push_back({"/combine", "must be \"grid\" (every combination, the default) or "
                                          "\"zip\" (the lists paired, all of one length)"});
    }
  }
  if (const auto name = document.find("name"); name != document.end()) {
    if (name->is_string() && !name->get<std::string>().empty() && name->get<std::string>().size() <= 200) {
      sweep.name = name->get<std::string>();
    } else {
      sweep.errors.push_back({"/name", "must be a string of 1 to 200 characters"});
    }
  }
  if (const auto tags = document.find("tags"); tags != document.end()) {
    if (!tags->is_object()) {
      sweep.errors.push_back({"/tags", "must be an object of string labels"});
      return;
    }
    for (const auto& [key, value] : tags->items()) {
      if (value.is_string()) {
        sweep.tags[key] = value.get<std::string>();
      } else {
        sweep.errors.push_back({"/tags" + pointer_token(key), "must be a string"});
      }
    }
  }
}

std::size_t member_count(const ParsedSweep& sweep) {
  if (sweep.combine == "zip") return sweep.varied.front().values.size();
  std::size_t count = 1;
  for (const VariedField& field : sweep.varied) {
    count *= field.values.size();
    if (count > (std::size_t{1} << 32)) break;  // far past any limit; no overflow
  }
  return count;
}

bool check_size(ParsedSweep& sweep, const SweepLimits& limits) {
  if (sweep.combine == "zip") {
    const std::size_t length = sweep.varied.front().values.size();
    for (const VariedField& field : sweep.varied) {
      if (field.values.size() != length) {
        sweep.errors.push_back({"/vary" + pointer_token(field.pointer),
                                "\"zip\" pairs the lists: this one has " +
                                    std::to_string(field.values.size()) + " values, " +
                                    sweep.varied.front().pointer + " has " + std::to_string(length)});
      }
    }
    if (!sweep.errors.empty()) return false;
  }
  const std::size_t count = member_count(sweep);
  if (count > limits.max_members) {
    sweep.errors.push_back({"/vary", "the sweep has " + std::to_string(count) + " members; at most " +
                                         std::to_string(limits.max_members) + " are allowed"});
    return false;
  }
  return true;
}

void expand(const json& base, ParsedSweep& sweep) {
  json tagged = base;
  // Tags the scenario gives as something else than an object are its parser's to report.
  const bool tags_mergeable = !tagged.contains("tags") || tagged["tags"].is_object();
  for (const auto& [key, value] : sweep.tags) {
    if (tags_mergeable) tagged["tags"][key] = value;
  }
  const std::size_t count = member_count(sweep);
  for (std::size_t index = 0; index < count; ++index) {
    SweepMember member{static_cast<int>(index), json::object(), tagged, {}};
    std::size_t rest = index;  // mixed radix, the last field fastest
    for (auto field = sweep.varied.rbegin(); field != sweep.varied.rend(); ++field) {
      const std::size_t n = field->values.size();
      const std::size_t pick = sweep.combine == "zip" ? index : rest % n;
      rest /= n;
      const json& value = field->values[pick];
      member.varied[field->pointer] = value;
      member.picks[field->pointer] = pick;
      member.scenario[json::json_pointer(field->pointer)] = value;
    }
    sweep.members.push_back(std::move(member));
  }
}

// Where a member's error belongs in the sweep document: the varied value it is at or under, or
// the base scenario.
std::string sweep_pointer(const ParsedSweep& sweep, const SweepMember& member,
                          const std::string& pointer) {
  for (const VariedField& field : sweep.varied) {
    const bool at = pointer == field.pointer;
    const bool under = pointer.size() > field.pointer.size() &&
                       pointer.compare(0, field.pointer.size(), field.pointer) == 0 &&
                       pointer[field.pointer.size()] == '/';
    if (!at && !under) continue;
    return "/vary" + pointer_token(field.pointer) + "/" +
           std::to_string(member.picks.at(field.pointer)) + pointer.substr(field.pointer.size());
  }
  const std::string tags = "/tags/";
  if (pointer.compare(0, tags.size(), tags) == 0) {
    const std::string key = json::json_pointer(pointer).back();
    if (sweep.tags.count(key) != 0) return pointer;  // the sweep's own tag
  }
  return "/scenario" + pointer;
}

}  // namespace

std::string pointer_token(const std::string& key) {
  std::string token = "/";
  for (const char c : key) {
    if (c == '~') {
      token += "~0";
    } else if (c == '/') {
      token += "~1";
    } else {
      token += c;
    }
  }
  return token;
}

std::vector<std::string> vary_order_of(const std::string& text) {
  const nlohmann::ordered_json document = nlohmann::ordered_json::parse(text, nullptr, false);
  std::vector<std::string> keys;
  if (!document.is_object() || !document.contains("vary") || !document["vary"].is_object()) {
    return keys;
  }
  for (const auto& [key, value] : document["vary"].items()) keys.push_back(key);
  return keys;
}

ParsedSweep parse_sweep(const json& document, const SweepLimits& limits,
                        const std::vector<std::string>& vary_order) {
  ParsedSweep sweep;
  if (!document.is_object()) {
    sweep.errors.push_back({"", "a sweep is an object: {\"scenario\": {...}, \"vary\": {...}}"});
    return sweep;
  }
  check_keys(document, sweep.errors);
  const auto scenario = document.find("scenario");
  if (scenario == document.end() || !scenario->is_object()) {
    sweep.errors.push_back({"/scenario", "required: the base scenario, an object"});
  }
  read_options(document, sweep);
  const json no_scenario = json::object();
  read_varied(document.value("vary", json()), scenario != document.end() ? *scenario : no_scenario,
              sweep);
  if (!sweep.errors.empty() || !check_size(sweep, limits)) return sweep;
  order_fields(sweep, vary_order);
  const auto scenario_name = scenario->find("name");
  if (sweep.name.empty() && scenario_name != scenario->end() && scenario_name->is_string()) {
    sweep.name = scenario_name->get<std::string>();
  }
  expand(*scenario, sweep);
  return sweep;
}

std::vector<MemberError> validate_members(const ParsedSweep& sweep, const ScenarioParser& parse,
                                          std::vector<ParsedScenario>& parsed) {
  std::vector<MemberError> errors;
  std::map<std::pair<std::string, std::string>, std::size_t> seen;  // -> index in errors
  parsed.clear();
  for (const SweepMember& member : sweep.members) {
    parsed.push_back(parse(member.scenario));
    for (const FieldError& error : parsed.back().errors) {
      const std::string pointer = sweep_pointer(sweep, member, error.pointer);
      const auto [entry, fresh] = seen.try_emplace({pointer, error.message}, errors.size());
      if (fresh) errors.push_back({pointer, error.message, {}});
      errors[entry->second].members.push_back(member.index);
    }
  }
  return errors;
}

json member_errors_to_json(const std::vector<MemberError>& errors) {
  json list = json::array();
  for (const MemberError& e : errors) {
    list.push_back({{"pointer", e.pointer}, {"message", e.message}, {"members", e.members}});
  }
  return list;
}

}  // namespace slopesph::api
