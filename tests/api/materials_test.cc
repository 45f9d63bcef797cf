// The soils of the contract: `material` (one soil) or `materials` with `material_zones`.
#include <gtest/gtest.h>

#include "tests/api/scenario_test_support.h"

namespace slopesph::api {
namespace {

using nlohmann::json;
using testing::describe;
using testing::message_at;

json layered() {
  return json::parse(R"({
    "geometry": {"type": "slope", "height_m": 20, "angle_deg": 40, "crest_width_m": 20,
                 "toe_width_m": 20, "foundation_depth_m": 10},
    "discretization": {"particle_spacing_m": 2},
    "materials": [
      {"name": "foundation", "youngs_modulus_pa": 8e8,
       "cohesion_peak_pa": 2e5, "cohesion_residual_pa": 1.5e5},
      {"name": "weak", "cohesion_peak_pa": 3e4, "cohesion_residual_pa": 2e4,
       "friction_angle_peak_deg": 10, "friction_angle_residual_deg": 8},
      {"name": "crust", "tensile_strength_pa": 1e4}
    ],
    "material_zones": [
      {"material": "weak", "elevation_range_m": [9, 11]},
      {"material": "crust", "elevation_range_m": [11, 100]},
      {"material": "weak", "vertices_m": [[0, 25], [10, 25], [10, 30], [0, 30]]}
    ]
  })");
}

TEST(Materials, ListAndZonesBindInOrderWithEachMaterialsDefaults) {
  const ParsedScenario parsed = parse_scenario(layered());
  ASSERT_TRUE(parsed.scenario) << describe(parsed);
  const Scenario& s = *parsed.scenario;
  ASSERT_EQ(s.materials.size(), 3u);
  EXPECT_EQ(s.materials[0].name, "foundation");
  EXPECT_DOUBLE_EQ(s.materials[0].youngs_modulus, 8e8);
  EXPECT_DOUBLE_EQ(s.materials[1].friction_angle_peak, 10.0 * kPi / 180.0);  // deg -> rad
  EXPECT_DOUBLE_EQ(s.materials[2].density, 1610.0);      // an absent value: seed Table 1's
  EXPECT_DOUBLE_EQ(s.materials[2].tensile_strength, 1e4);
  EXPECT_TRUE(std::isinf(s.materials[1].tensile_strength));  // absent: no cut-off
  ASSERT_EQ(s.material_zones.size(), 3u);
  EXPECT_EQ(s.material_zones[0].material, 1);
  EXPECT_DOUBLE_EQ(s.material_zones[0].bottom, 9.0);
  EXPECT_DOUBLE_EQ(s.material_zones[0].top, 11.0);
  EXPECT_EQ(s.material_zones[1].material, 2);
  EXPECT_EQ(s.material_zones[2].material, 1);
  EXPECT_EQ(s.material_zones[2].vertices.size(), 4u);
}

TEST(Materials, OneMaterialStaysTheDefaultForm) {
  const ParsedScenario parsed =
      parse_scenario(json::parse(R"({"material": {"cohesion_peak_pa": 2e5}})"));
  ASSERT_TRUE(parsed.scenario) << describe(parsed);
  ASSERT_EQ(parsed.scenario->materials.size(), 1u);
  EXPECT_DOUBLE_EQ(parsed.scenario->materials[0].cohesion_peak, 2e5);
  EXPECT_TRUE(parsed.scenario->material_zones.empty());
}

TEST(Materials, MaterialAndMaterialsTogetherAreRefused) {
  json doc = layered();
  doc["material"] = json::object();
  const ParsedScenario parsed = parse_scenario(doc);
  EXPECT_NE(message_at(parsed, "/materials").find("not both"), std::string::npos)
      << describe(parsed);
}

TEST(Materials, ZonesWithoutMaterialsAreRefused) {
  const ParsedScenario parsed = parse_scenario(json::parse(
      R"({"material_zones": [{"material": "soil", "elevation_range_m": [0, 5]}]})"));
  EXPECT_NE(message_at(parsed, "/material_zones").find("absent"), std::string::npos)
      << describe(parsed);
}

TEST(Materials, EveryMistakeIsReportedAtItsPointer) {
  json doc = layered();
  doc["materials"][2]["name"] = "weak";                       // repeated
  doc["materials"][1]["cohesion_residual_pa"] = 5e4;          // above its peak 3e4
  doc["materials"][0]["dilation_angle_deg"] = 3;              // above its friction 5.9 ...
  doc["materials"][0]["friction_angle_residual_deg"] = 2;     // ... once the residual is 2
  doc["material_zones"][0]["material"] = "clay";              // not listed
  doc["material_zones"][1]["elevation_range_m"] = {20, 11};   // reversed
  const ParsedScenario parsed = parse_scenario(doc);
  EXPECT_FALSE(parsed.scenario);
  EXPECT_NE(message_at(parsed, "/materials/2/name").find("repeats"), std::string::npos)
      << describe(parsed);
  EXPECT_NE(message_at(parsed, "/materials/1/cohesion_residual_pa").find("must not exceed"),
            std::string::npos)
      << describe(parsed);
  EXPECT_NE(message_at(parsed, "/materials/0/dilation_angle_deg").find("must not exceed"),
            std::string::npos)
      << describe(parsed);
  EXPECT_NE(message_at(parsed, "/material_zones/0/material").find("names no material"),
            std::string::npos)
      << describe(parsed);
  EXPECT_NE(message_at(parsed, "/material_zones/1/elevation_range_m").find("bottom < top"),
            std::string::npos)
      << describe(parsed);
}

// A mistake in a zone's own fields (both forms at once) leaves the rules across zones unrun, so
// it is reported once, at the zone.
TEST(Materials, AZoneGivesALayerOrARegionNotBoth) {
  json doc = layered();
  doc["material_zones"][2]["elevation_range_m"] = {0, 1};
  const ParsedScenario parsed = parse_scenario(doc);
  EXPECT_FALSE(parsed.scenario);
  EXPECT_NE(message_at(parsed, "/material_zones/2/vertices_m").find("only one of"),
            std::string::npos)
      << describe(parsed);
}

// The pair sums are volume weighted (solver/csph.h), so soils of different density may meet.
TEST(Materials, LayersOfDifferentDensityAreAccepted) {
  json doc = layered();
  doc["materials"][1]["density_kg_m3"] = 1900;
  const ParsedScenario parsed = parse_scenario(doc);
  ASSERT_TRUE(parsed.scenario) << describe(parsed);
  EXPECT_DOUBLE_EQ(parsed.scenario->materials[1].density, 1900.0);
}

TEST(Materials, ANameIsRequiredAndTheListIsBounded) {
  json doc = layered();
  doc["materials"][0].erase("name");
  EXPECT_FALSE(message_at(parse_scenario(doc), "/materials/0/name").empty());
  doc = layered();
  doc["materials"] = json::array();
  EXPECT_FALSE(message_at(parse_scenario(doc), "/materials").empty());
}

}  // namespace
}  // namespace slopesph::api
