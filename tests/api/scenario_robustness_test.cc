// parse_scenario never throws nor crashes on bad input: every value of a full document, replaced in
// turn by values of every JSON type and by extremes, gives either a scenario or located errors,
// never the "internal error" that stands for a gap in the declarations.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "api/scenario_json.h"
#include "tests/api/scenario_test_support.h"

namespace slopesph::api {
namespace {

using nlohmann::json;

// A document that uses every form worth mutating: a polygon, a record, Rayleigh coefficients.
json full_document() {
  json doc = parse_scenario(json::object()).normalized;
  doc["discretization"]["particle_spacing_m"] = 2.0;  // keeps each parse cheap
  doc["tags"] = {{"site", "A"}};
  doc["geometry"] = {{"type", "polygon"}, {"vertices_m", {{0, 0}, {60, 0}, {60, 20}, {0, 20}}}};
  doc["ground_motion"] = {
      {"type", "record"}, {"time_step_s", 0.01}, {"acceleration_g", {0, 0.1, -0.2}}};
  doc["damping"]["rayleigh"] = {{"alpha_per_s", 0.1}, {"beta_s", 0.0}};
  doc["output"]["monitors"] = {{{"name", "top"}, {"x_m", 30}, {"y_m", 20}}};
  return doc;
}

const std::vector<json>& replacements() {
  static const std::vector<json> values = {nullptr,
                                           true,
                                           "text",
                                           "",
                                           -1,
                                           0,
                                           1.0e300,
                                           -1.0e300,
                                           18446744073709551615u,
                                           0.5,
                                           1.0e-300,
                                           json::array(),
                                           json::array({1, 2}),
                                           json::object(),
                                           json::object({{"type", "polygon"}})};
  return values;
}

void expect_clean_parse(const json& doc, const std::string& where) {
  ParsedScenario p;
  ASSERT_NO_THROW(p = parse_scenario(doc)) << where;
  EXPECT_EQ(p.scenario.has_value(), p.errors.empty()) << where;
  for (const FieldError& e : p.errors) {
    EXPECT_EQ(e.message.find("internal error"), std::string::npos) << where << ": " << e.message;
    EXPECT_TRUE(e.pointer.empty() || e.pointer.front() == '/') << where << ": " << e.pointer;
    EXPECT_FALSE(e.message.empty()) << where;
  }
}

TEST(ScenarioRobustness, FullDocumentIsValid) {
  const ParsedScenario p = parse_scenario(full_document());
  EXPECT_TRUE(p.errors.empty()) << testing::describe(p);
}

TEST(ScenarioRobustness, EveryValueReplacedByEveryKindOfValue) {
  const json original = full_document();
  const json flat = original.flatten();  // "/material/poisson_ratio" -> value, lists included
  for (const auto& [pointer, value] : flat.items()) {
    for (const json& replacement : replacements()) {
      json doc = original;
      doc[json::json_pointer(pointer)] = replacement;
      expect_clean_parse(doc, pointer + " = " + replacement.dump());
    }
  }
}

TEST(ScenarioRobustness, EveryObjectReplacedOrEmptied) {
  const json original = full_document();
  for (const auto& [key, value] : original.items()) {
    if (!value.is_object()) continue;
    for (const json& replacement : replacements()) {
      json doc = original;
      doc[key] = replacement;
      expect_clean_parse(doc, "/" + key + " = " + replacement.dump());
    }
  }
}

}  // namespace
}  // namespace slopesph::api
