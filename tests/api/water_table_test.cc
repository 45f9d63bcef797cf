// The water table of the contract: `water_table` and each material's saturated_density_kg_m3.
#include <cmath>

#include <gtest/gtest.h>

#include "tests/api/scenario_test_support.h"

namespace slopesph::api {
namespace {

using nlohmann::json;
using testing::describe;
using testing::message_at;

// The slope of geometry: toe platform y = 10 m over x in [0, 20], a 45-degree face to the crest
// y = 30 m at x = 40, crest platform to x = 60.
json with_water(const json& water_table, const json& material = json::object()) {
  json doc = json::parse(R"({
    "geometry": {"type": "slope", "height_m": 20, "angle_deg": 45, "crest_width_m": 20,
                 "toe_width_m": 20, "foundation_depth_m": 10},
    "discretization": {"particle_spacing_m": 2}
  })");
  doc["water_table"] = water_table;
  doc["material"] = material;
  return doc;
}

TEST(WaterTableContract, LineDensitiesAndHeadBindInSi) {
  const ParsedScenario parsed = parse_scenario(
      with_water(json::parse(R"({"vertices_m": [[-1, 8], [20, 9], [61, 20]],
                                 "pore_pressure": "parallel_seepage"})"),
                 json::parse(R"({"density_kg_m3": 1700, "saturated_density_kg_m3": 2000})")));
  ASSERT_TRUE(parsed.scenario) << describe(parsed);
  const Scenario& s = *parsed.scenario;
  ASSERT_EQ(s.water_table.vertices.size(), 3u);
  EXPECT_DOUBLE_EQ(s.water_table.vertices[1].y(), 9.0);
  EXPECT_DOUBLE_EQ(s.water_table.water_density, 1000.0);  // the default
  EXPECT_EQ(s.water_table.head, WaterTable::Head::parallel_seepage);
  EXPECT_DOUBLE_EQ(s.materials[0].density, 1700.0);
  EXPECT_DOUBLE_EQ(saturated_density(s.materials[0]), 2000.0);
}

TEST(WaterTableContract, TodaysDocumentsStayDryAndUnchanged) {
  const ParsedScenario parsed =
      parse_scenario(json::parse(R"({"material": {"density_kg_m3": 1700}})"));
  ASSERT_TRUE(parsed.scenario) << describe(parsed);
  EXPECT_TRUE(parsed.scenario->water_table.vertices.empty());
  EXPECT_FALSE(parsed.normalized.contains("water_table")) << "no defaults walked in";
  // Absent: the saturated density is the density.
  EXPECT_TRUE(std::isnan(parsed.scenario->materials[0].saturated_density));
  EXPECT_DOUBLE_EQ(saturated_density(parsed.scenario->materials[0]), 1700.0);
}

TEST(WaterTableContract, BadLinesAreNamedByPointer) {
  // Not increasing in x.
  ParsedScenario p =
      parse_scenario(with_water({{"vertices_m", {{-1, 5}, {30, 6}, {30, 7}, {61, 7}}}}));
  EXPECT_NE(message_at(p, "/water_table/vertices_m/2").find("x must increase"), std::string::npos)
      << describe(p);
  // Short of the soil's right edge (x = 60).
  p = parse_scenario(with_water({{"vertices_m", {{0, 5}, {50, 5}}}}));
  EXPECT_NE(message_at(p, "/water_table/vertices_m").find("must span the soil"), std::string::npos)
      << describe(p);
  // Above the toe platform (y = 10).
  p = parse_scenario(with_water({{"vertices_m", {{0, 12}, {60, 12}}}}));
  EXPECT_NE(message_at(p, "/water_table/vertices_m").find("above the ground surface"),
            std::string::npos)
      << describe(p);
  // A line on the ground surface itself is allowed (a saturated face).
  p = parse_scenario(with_water({{"vertices_m", {{0, 10}, {20, 10}, {40, 30}, {60, 30}}}}));
  EXPECT_TRUE(p.scenario) << describe(p);
  // Required, typed, unknown keys.
  p = parse_scenario(with_water({{"water_density_kg_m3", 1000}, {"depth_m", 3}}));
  EXPECT_NE(message_at(p, "/water_table/vertices_m").find("missing required key"),
            std::string::npos)
      << describe(p);
  EXPECT_FALSE(message_at(p, "/water_table/depth_m").empty()) << describe(p);
  p = parse_scenario(
      with_water({{"vertices_m", {{0, 5}, {60, 5}}}, {"pore_pressure", "artesian"}}));
  EXPECT_FALSE(message_at(p, "/water_table/pore_pressure").empty()) << describe(p);
}

TEST(WaterTableContract, SaturatedDensityIsNotBelowTheDensity) {
  ParsedScenario p =
      parse_scenario(with_water({{"vertices_m", {{0, 5}, {60, 5}}}},
                                {{"density_kg_m3", 1900}, {"saturated_density_kg_m3", 1800}}));
  EXPECT_NE(message_at(p, "/material/saturated_density_kg_m3").find("must not be below"),
            std::string::npos)
      << describe(p);
  json doc = json::parse(R"({"materials": [{"name": "a"}, {"name": "b",
                             "saturated_density_kg_m3": 1500}]})");
  p = parse_scenario(doc);
  EXPECT_NE(message_at(p, "/materials/1/saturated_density_kg_m3").find("must not be below"),
            std::string::npos)
      << describe(p);
}

}  // namespace
}  // namespace slopesph::api
