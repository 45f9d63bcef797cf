// Monitors placed by landmark (api/landmarks.h): where each lands on slopes of several sizes,
// offsets, a polygon's crest, and the errors for what a geometry lacks or a mixed form.
#include "api/landmarks.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "api/scenario_json.h"

namespace slopesph::api {
namespace {

using nlohmann::json;

json slope(double height, double angle_deg, json monitors) {
  return {{"geometry",
           {{"type", "slope"},
            {"height_m", height},
            {"angle_deg", angle_deg},
            {"crest_width_m", 20},
            {"toe_width_m", 15},
            {"foundation_depth_m", 8}}},
          {"discretization", {{"particle_spacing_m", 2.0}}},
          {"output", {{"monitors", std::move(monitors)}}}};
}

json by_landmark(const std::string& name, const std::string& landmark, json offset = nullptr) {
  json monitor = {{"name", name}, {"landmark", landmark}};
  if (!offset.is_null()) monitor["offset_m"] = std::move(offset);
  return monitor;
}

Vec2 position(const ParsedScenario& parsed, std::size_t i) {
  return parsed.scenario->output.monitors.at(i).position;
}

// The closed form of each landmark on a slope of height H, face angle a, toe platform 15 m,
// crest platform 20 m and foundation 8 m: one monitor list serves every size.
TEST(Landmarks, EachLandsOnItsPointOfAnySlope) {
  const json monitors = json::array(
      {by_landmark("crest", "crest"), by_landmark("edge", "crest_edge"), by_landmark("toe", "toe"),
       by_landmark("face", "mid_face"), by_landmark("below", "foundation_below_toe")});
  for (const auto& [height, angle] : {std::pair{40.0, 45.0}, {25.0, 30.0}, {60.0, 65.0}}) {
    SCOPED_TRACE("height " + std::to_string(height) + ", angle " + std::to_string(angle));
    const ParsedScenario parsed = parse_scenario(slope(height, angle, monitors));
    ASSERT_TRUE(parsed.errors.empty()) << errors_to_json(parsed.errors).dump();
    const double edge_x = 15.0 + height / std::tan(angle * 3.14159265358979323846 / 180.0);
    const double top = 8.0 + height;
    EXPECT_NEAR(position(parsed, 0).x(), edge_x + 10.0, 1e-9);  // middle of the 20 m crest
    EXPECT_NEAR(position(parsed, 0).y(), top, 1e-9);
    EXPECT_NEAR(position(parsed, 1).x(), edge_x, 1e-9);
    EXPECT_NEAR(position(parsed, 1).y(), top, 1e-9);
    EXPECT_EQ(position(parsed, 2), Vec2(15.0, 8.0));
    EXPECT_NEAR(position(parsed, 3).x(), 0.5 * (edge_x + 15.0), 1e-9);
    EXPECT_NEAR(position(parsed, 3).y(), 0.5 * (top + 8.0), 1e-9);
    EXPECT_EQ(position(parsed, 4), Vec2(15.0, 4.0));
  }
}

TEST(Landmarks, AnOffsetMovesTheLandmarkOrTheGivenPoint) {
  const ParsedScenario parsed = parse_scenario(
      slope(40, 45,
            json::array({by_landmark("behind", "crest_edge", {5, -1}),
                         {{"name", "given"}, {"x_m", 20}, {"y_m", 5}, {"offset_m", {1, 1}}}})));
  ASSERT_TRUE(parsed.errors.empty()) << errors_to_json(parsed.errors).dump();
  EXPECT_NEAR(position(parsed, 0).x(), 15.0 + 40.0 + 5.0, 1e-9);
  EXPECT_NEAR(position(parsed, 0).y(), 47.0, 1e-9);
  EXPECT_EQ(position(parsed, 1), Vec2(21.0, 6.0));
}

TEST(Landmarks, APolygonHasItsHighestVertexAsCrestAndNoFace) {
  const json polygon = {{"type", "polygon"},
                        {"vertices_m", {{0, 0}, {60, 0}, {60, 30}, {40, 30}, {20, 10}, {0, 10}}}};
  json document = {
      {"geometry", polygon},
      {"discretization", {{"particle_spacing_m", 2.0}}},
      {"output", {{"monitors", {by_landmark("top", "crest"), by_landmark("t", "toe")}}}}};
  const ParsedScenario parsed = parse_scenario(document);
  ASSERT_EQ(parsed.errors.size(), 1u) << errors_to_json(parsed.errors).dump();
  EXPECT_EQ(parsed.errors[0].pointer, "/output/monitors/1/landmark");
  EXPECT_NE(parsed.errors[0].message.find("no toe"), std::string::npos);
  document["output"]["monitors"] = {by_landmark("top", "crest_edge")};
  const ParsedScenario crest = parse_scenario(document);
  ASSERT_TRUE(crest.errors.empty()) << errors_to_json(crest.errors).dump();
  EXPECT_EQ(position(crest, 0), Vec2(60.0, 30.0));  // the first highest vertex
}

TEST(Landmarks, ExactlyOneOfCoordinatesOrALandmark) {
  for (const json& monitor : {json{{"name", "both"}, {"x_m", 20}, {"y_m", 5}, {"landmark", "toe"}},
                              json{{"name", "half"}, {"x_m", 20}}, json{{"name", "neither"}},
                              json{{"name", "unknown"}, {"landmark", "summit"}}}) {
    SCOPED_TRACE(monitor.dump());
    const ParsedScenario parsed = parse_scenario(slope(40, 45, json::array({monitor})));
    EXPECT_FALSE(parsed.scenario);
    ASSERT_FALSE(parsed.errors.empty());
    EXPECT_EQ(parsed.errors[0].pointer.rfind("/output/monitors/0", 0), 0u)
        << parsed.errors[0].pointer;
  }
}

TEST(Landmarks, AnOffsetOutOfTheSoilIsRefusedLikeAnyPoint) {
  const ParsedScenario parsed =
      parse_scenario(slope(40, 45, json::array({by_landmark("sky", "crest", {0, 30})})));
  ASSERT_EQ(parsed.errors.size(), 1u);
  EXPECT_EQ(parsed.errors[0].pointer, "/output/monitors/0");
  EXPECT_NE(parsed.errors[0].message.find("outside the soil"), std::string::npos);
}

}  // namespace
}  // namespace slopesph::api
