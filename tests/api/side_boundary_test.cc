// Side boundaries against the geometry (api/side_checks.cc): periodic sides need the same soil
// column at both sides, free-field sides need vertical sides standing on the base, and roller
// walls take any outline.
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/api/scenario_test_support.h"

namespace slopesph::api {
namespace {

using nlohmann::json;
using testing::describe;
using ::testing::HasSubstr;
using testing::message_at;

constexpr const char* kSide = "/discretization/side_boundary";

json with_sides(const std::string& side, json geometry = json::object()) {
  json document = {{"discretization", {{"particle_spacing_m", 2}, {"side_boundary", side}}}};
  if (!geometry.empty()) {
    document["geometry"] = std::move(geometry);
    document["output"] = {{"monitors", json::array()}};
  }
  return document;
}

json polygon(const json& vertices) { return {{"type", "polygon"}, {"vertices_m", vertices}}; }

TEST(SideBoundary, ASlopeRefusesPeriodicSidesNamingBothColumns) {
  // The default slope: 10 m of foundation at the toe side, 10 + 40 m at the crest side.
  const ParsedScenario parsed = parse_scenario(with_sides("periodic"));
  EXPECT_FALSE(parsed.scenario);
  EXPECT_EQ(message_at(parsed, kSide),
            "\"periodic\" repeats the model sideways, which needs the same column of soil at "
            "both sides (level ground), but the left side column holds soil from y = 0 m to 10 m "
            "and the right one soil from y = 0 m to 50 m; use \"roller\" or \"free_field\" for a "
            "slope")
      << describe(parsed);
}

TEST(SideBoundary, PeriodicSidesTakeAnOutlineWithTheSameColumnAtBothSides) {
  // Level ground, and a ridge in the middle of level sides: both columns hold 0-20 m.
  for (const json& vertices :
       {json::parse("[[0, 0], [60, 0], [60, 20], [0, 20]]"),
        json::parse("[[0, 0], [60, 0], [60, 20], [40, 20], [30, 30], [20, 20], [0, 20]]")}) {
    const ParsedScenario parsed = parse_scenario(with_sides("periodic", polygon(vertices)));
    EXPECT_TRUE(parsed.scenario) << vertices << ": " << describe(parsed);
  }
}

TEST(SideBoundary, PeriodicSidesRefuseALevelOutlineOneRowHigherOnTheRight) {
  const ParsedScenario parsed = parse_scenario(
      with_sides("periodic", polygon(json::parse("[[0, 0], [60, 0], [60, 22], [0, 20]]"))));
  EXPECT_FALSE(parsed.scenario);
  EXPECT_THAT(message_at(parsed, kSide), HasSubstr("0 m to 20 m and the right one soil from "
                                                   "y = 0 m to 22 m"))
      << describe(parsed);
}

TEST(SideBoundary, FreeFieldSidesRefuseASlantedSideNamingIt) {
  // The left side runs from the base at (0, 0) up to (20, 10): no vertical edge there.
  const json vertices = json::parse("[[0, 0], [150, 0], [150, 50], [100, 50], [60, 10], [20, 10]]");
  const ParsedScenario parsed = parse_scenario(with_sides("free_field", polygon(vertices)));
  EXPECT_FALSE(parsed.scenario);
  EXPECT_EQ(message_at(parsed, kSide),
            "\"free_field\" needs vertical sides standing on the base, for the free-field column "
            "beside each, but the outline has no vertical edge at its left side (x = 0 m, from "
            "the base at y = 0 m): make that side vertical or use \"roller\"")
      << describe(parsed);
  // The same outline between roller walls: the slanted side is a free face beside the wall.
  EXPECT_TRUE(parse_scenario(with_sides("roller", polygon(vertices))).scenario);
}

TEST(SideBoundary, FreeFieldSidesRefuseASideThatDoesNotReachTheBase) {
  // The right side is vertical from y = 5 m up, over a slanted bottom: it stands on no base.
  const ParsedScenario parsed = parse_scenario(with_sides(
      "free_field", polygon(json::parse("[[0, 0], [100, 0], [120, 5], [120, 30], [0, 30]]"))));
  EXPECT_FALSE(parsed.scenario);
  EXPECT_THAT(message_at(parsed, kSide), HasSubstr("at its right side (x = 120 m"))
      << describe(parsed);
}

TEST(SideBoundary, FreeFieldSidesTakeTheSlopeAndSidesVerticalWithinHalfASpacing) {
  EXPECT_TRUE(parse_scenario(with_sides("free_field")).scenario);
  // The left edge leans 1 m over 20 m, half the 2 m spacing: the outer column holds it whole.
  const ParsedScenario parsed = parse_scenario(
      with_sides("free_field", polygon(json::parse("[[0, 0], [60, 0], [60, 20], [1, 20]]"))));
  EXPECT_TRUE(parsed.scenario) << describe(parsed);
  const ParsedScenario leaning = parse_scenario(
      with_sides("free_field", polygon(json::parse("[[0, 0], [60, 0], [60, 20], [1.5, 20]]"))));
  EXPECT_THAT(message_at(leaning, kSide), HasSubstr("left side")) << describe(leaning);
}

}  // namespace
}  // namespace slopesph::api
