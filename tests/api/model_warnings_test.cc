// Warnings about the model a legal document builds (solver/model_warnings.h): a material zone or
// a water table that places no particle, parts of the geometry thinner than the spacing resolves,
// and a run's summary that carries them (trust.h). A geometry that places no soil particle at all
// is an error instead (api/scenario_checks.cc).
#include <algorithm>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "solver/model_warnings.h"
#include "solver/simulation_impl.h"
#include "tests/api/scenario_test_support.h"

namespace slopesph::api {
namespace {

using nlohmann::json;
using testing::describe;
using ::testing::HasSubstr;
using testing::message_at;

// The default slope at 2 m (40 m face on 10 m of foundation), with the keys given on top.
Scenario bound(const json& extra) {
  json document = {{"discretization", {{"particle_spacing_m", 2}}}};
  document.update(extra, true);
  const ParsedScenario parsed = parse_scenario(document);
  EXPECT_TRUE(parsed.scenario) << describe(parsed);
  return parsed.scenario ? *parsed.scenario : Scenario{};
}

std::vector<std::string> codes(const std::vector<Warning>& warnings) {
  std::vector<std::string> out;
  for (const Warning& w : warnings) out.push_back(w.code);
  return out;
}

const Warning* find(const std::vector<Warning>& warnings, const std::string& code) {
  const auto it = std::find_if(warnings.begin(), warnings.end(),
                               [&](const Warning& w) { return w.code == code; });
  return it == warnings.end() ? nullptr : &*it;
}

json two_soils(const json& zones) {
  return {{"materials", {{{"name", "sand"}}, {{"name", "clay"}}}}, {"material_zones", zones}};
}

TEST(ModelWarnings, TheSeedSlopeAndItsDocumentedLayersGetNone) {
  EXPECT_EQ(codes(model_warnings(bound(json::object()))), std::vector<std::string>{});
  // A clay layer across the foundation, and a water table inside the soil.
  const Scenario layered =
      bound(two_soils({{{"material", "clay"}, {"elevation_range_m", {0, 6}}}}));
  EXPECT_EQ(codes(model_warnings(layered)), std::vector<std::string>{});
  const Scenario wet = bound({{"water_table", {{"vertices_m", {{0, 5}, {200, 5}}}}}});
  EXPECT_EQ(codes(model_warnings(wet)), std::vector<std::string>{});
}

TEST(ModelWarnings, AZoneAboveTheGroundIsNamedByItsPointer) {
  // The crest is at 50 m: a layer from 100 to 200 m holds no soil.
  const Scenario s = bound(two_soils({{{"material", "clay"}, {"elevation_range_m", {0, 6}}},
                                      {{"material", "clay"}, {"elevation_range_m", {100, 200}}}}));
  const std::vector<Warning> warnings = model_warnings(s);
  ASSERT_EQ(codes(warnings), std::vector<std::string>{"material_zone_empty"});
  EXPECT_THAT(warnings[0].message, HasSubstr("material zone /material_zones/1 (material \"clay\") "
                                             "places no particle: it holds none of the soil's "
                                             "lattice points at dp = 2 m"));
}

TEST(ModelWarnings, AZoneOutsideTheDomainOrCoveredByLaterZonesIsNamed) {
  const Scenario s = bound(two_soils(
      {{{"material", "clay"}, {"vertices_m", {{-50, 0}, {-10, 0}, {-10, 20}}}},  // left of x = 0
       {{"material", "clay"}, {"elevation_range_m", {0, 4}}},  // covered by the next one
       {{"material", "sand"}, {"elevation_range_m", {-1, 10}}}}));
  const std::vector<Warning> warnings = model_warnings(s);
  ASSERT_EQ(codes(warnings),
            (std::vector<std::string>{"material_zone_empty", "material_zone_empty"}));
  EXPECT_THAT(warnings[0].message, HasSubstr("/material_zones/0 (material \"clay\")"));
  EXPECT_THAT(warnings[1].message, HasSubstr("/material_zones/1 (material \"clay\")"));
  EXPECT_THAT(warnings[1].message, HasSubstr("particles it holds all lie in later zones"));
}

TEST(ModelWarnings, AWaterTableBelowTheBaseIsNamed) {
  for (const double y : {-5.0, 0.0}) {  // under the base, and at its top: no soil below either
    const Scenario s = bound({{"water_table", {{"vertices_m", {{0, y}, {200, y}}}}}});
    const std::vector<Warning> warnings = model_warnings(s);
    const Warning* w = find(warnings, "water_table_empty");
    ASSERT_NE(w, nullptr) << y;
    EXPECT_THAT(w->message, HasSubstr("no particle lies below the water table "
                                      "(/water_table/vertices_m)"));
  }
}

TEST(ModelWarnings, PartsThinnerThanTheSpacingResolvesAreNamed) {
  // At 2 m: a 1 m foundation (0.5 dp, below 2) and a 3 m face (below 4h = 4.8 dp = 9.6 m).
  const Scenario s =
      bound({{"geometry", {{"type", "slope"}, {"foundation_depth_m", 1}, {"height_m", 3}}},
             {"output", {{"monitors", json::array()}}}});
  const std::vector<Warning> warnings = model_warnings(s);
  const Warning* w = find(warnings, "geometry_under_resolved");
  ASSERT_NE(w, nullptr);
  EXPECT_THAT(w->message, HasSubstr("the face height (geometry.height_m) 3 m (1.5 particle "
                                    "spacings, below 4.8)"));
  EXPECT_THAT(w->message, HasSubstr("the foundation (geometry.foundation_depth_m) 1 m (0.5 "
                                    "particle spacings, below 2)"));
  EXPECT_THAT(w->message, ::testing::Not(HasSubstr("platform")));
  // At the thresholds: a 4 m foundation (2 dp) under a 10 m face (above 4h = 9.6 m).
  const Scenario edge =
      bound({{"geometry", {{"type", "slope"}, {"foundation_depth_m", 4}, {"height_m", 10}}},
             {"output", {{"monitors", json::array()}}}});
  EXPECT_EQ(codes(model_warnings(edge)), std::vector<std::string>{});
  // A polygon one lattice row thick.
  const Scenario sheet = bound(
      {{"geometry", {{"type", "polygon"}, {"vertices_m", {{0, 0}, {40, 0}, {40, 3}, {0, 3}}}}},
       {"output", {{"monitors", json::array()}}}});
  EXPECT_EQ(codes(model_warnings(sheet)), std::vector<std::string>{"geometry_under_resolved"});
}

TEST(ModelWarnings, AGeometryThatPlacesNoSoilParticleIsAnError) {
  const ParsedScenario parsed = parse_scenario(json::parse(R"({
    "geometry": {"type": "polygon", "vertices_m": [[0, 0], [1, 0], [0, 0.5]]},
    "discretization": {"particle_spacing_m": 2}, "output": {"monitors": []}})"));
  EXPECT_FALSE(parsed.scenario);
  EXPECT_THAT(message_at(parsed, "/discretization/particle_spacing_m"),
              HasSubstr("places no soil particle"))
      << describe(parsed);
}

// A short run at 4 m: the summary a run writes carries the model's warnings with the rest.
TEST(ModelWarnings, ARunsSummaryCarriesThem) {
  Scenario s = bound({{"discretization", {{"particle_spacing_m", 4}}},
                      {"water_table", {{"vertices_m", {{0, -5}, {200, -5}}}}},
                      {"gravity_loading", {{"duration_s", 0.2}}},
                      {"ground_motion", {{"type", "none"}, {"duration_s", 0.05}}},
                      {"output", {{"monitors", json::array()}}}});
  SimulationImpl sim(s, RunOptions{1});
  Observer quiet;
  const Summary summary = sim.run(quiet, CancelToken{});
  EXPECT_NE(find(summary.warnings, "water_table_empty"), nullptr)
      << ::testing::PrintToString(codes(summary.warnings));
}

}  // namespace
}  // namespace slopesph::api
