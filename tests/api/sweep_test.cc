// Sweep documents (api/sweep.h): the grid and zip expansions, what each member carries, and the
// errors of a sweep and of its members, each at its pointer into the sweep document.
#include "api/sweep.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace slopesph::api {
namespace {

using nlohmann::json;

json base_scenario() {
  return {{"name", "screen"},
          {"tags", {{"site", "A"}}},
          {"geometry", {{"type", "slope"}, {"height_m", 10}, {"angle_deg", 45}}},
          {"ground_motion", {{"type", "sine"}, {"amplitude_gal", 300}}},
          {"discretization", {{"particle_spacing_m", 2.0}}}};
}

json sweep(json vary, json extra = json::object()) {
  json document = {{"scenario", base_scenario()}, {"vary", std::move(vary)}};
  document.update(extra);
  return document;
}

std::set<std::string> pointers(const std::vector<FieldError>& errors) {
  std::set<std::string> set;
  for (const FieldError& e : errors) set.insert(e.pointer);
  return set;
}

TEST(Sweep, GridHasEveryCombinationTheLastFieldFastest) {
  const ParsedSweep parsed = parse_sweep(
      sweep({{"/ground_motion/amplitude_gal", {300, 450, 600}}, {"/geometry/angle_deg", {40, 45}}}),
      {});
  ASSERT_TRUE(parsed.errors.empty());
  ASSERT_EQ(parsed.members.size(), 6u);  // 3 x 2
  // Pointers sorted: /geometry/angle_deg first, so /ground_motion/amplitude_gal varies fastest.
  const int angles[] = {40, 40, 40, 45, 45, 45};
  const int amplitudes[] = {300, 450, 600, 300, 450, 600};
  std::set<std::pair<int, int>> combinations;
  for (const SweepMember& member : parsed.members) {
    const int i = member.index;
    EXPECT_EQ(member.varied["/geometry/angle_deg"], angles[i]);
    EXPECT_EQ(member.varied["/ground_motion/amplitude_gal"], amplitudes[i]);
    EXPECT_EQ(member.scenario["geometry"]["angle_deg"], angles[i]);
    EXPECT_EQ(member.scenario["ground_motion"]["amplitude_gal"], amplitudes[i]);
    EXPECT_EQ(member.scenario["geometry"]["height_m"], 10);  // the rest of the base kept
    combinations.insert({angles[i], amplitudes[i]});
  }
  EXPECT_EQ(combinations.size(), 6u);
  EXPECT_EQ(parsed.name, "screen");  // the scenario's name when the sweep has none
}

TEST(Sweep, ZipPairsTheListsAndTagsEveryMember) {
  const ParsedSweep parsed =
      parse_sweep(sweep({{"/ground_motion/amplitude_gal", {300, 600}}, {"/geometry/angle_deg", {40, 45}}},
                        {{"combine", "zip"}, {"name", "pairs"}, {"tags", {{"campaign", "c1"}}}}),
                  {});
  ASSERT_TRUE(parsed.errors.empty());
  ASSERT_EQ(parsed.members.size(), 2u);
  EXPECT_EQ(parsed.members[1].varied["/geometry/angle_deg"], 45);
  EXPECT_EQ(parsed.members[1].varied["/ground_motion/amplitude_gal"], 600);
  EXPECT_EQ(parsed.members[0].scenario["tags"], json({{"site", "A"}, {"campaign", "c1"}}));
  EXPECT_EQ(parsed.name, "pairs");
}

TEST(Sweep, AFieldTheBaseLacksMayBeAddedUnderAnExistingObject) {
  const ParsedSweep parsed = parse_sweep(sweep({{"/material/cohesion_pa", {1e4, 2e4}}}), {});
  EXPECT_EQ(pointers(parsed.errors), std::set<std::string>{"/vary/~1material~1cohesion_pa"});
  const ParsedSweep added = parse_sweep(sweep({{"/geometry/toe_width_m", {10, 20}}}), {});
  ASSERT_TRUE(added.errors.empty());
  EXPECT_EQ(added.members[1].scenario["geometry"]["toe_width_m"], 20);
}

TEST(Sweep, ErrorsOfTheDocumentAreAllReportedAtTheirPointers) {
  const ParsedSweep parsed = parse_sweep(
      {{"scenario", base_scenario()},
       {"vary", {{"geometry/angle_deg", {40}}, {"/geometry/angle_deg/x", {1}}, {"/name", json::array()}}},
       {"combine", "product"},
       {"tag", {{"a", "b"}}},
       {"tags", {{"n", 3}}}},
      {});
  EXPECT_EQ(pointers(parsed.errors),
            (std::set<std::string>{"/tag", "/combine", "/tags/n", "/vary/geometry~1angle_deg",
                                   "/vary/~1geometry~1angle_deg~1x", "/vary/~1name"}));
  EXPECT_TRUE(parsed.members.empty());
  for (const FieldError& e : parsed.errors) {
    if (e.pointer == "/tag") {
      EXPECT_NE(e.message.find("did you mean 'tags'"), std::string::npos);
    }
  }
}

TEST(Sweep, ZipListsOfUnequalLengthAndTooManyMembersAreRefused) {
  const ParsedSweep zip = parse_sweep(
      sweep({{"/ground_motion/amplitude_gal", {300, 600}}, {"/geometry/angle_deg", {40}}},
            {{"combine", "zip"}}),
      {});
  EXPECT_EQ(pointers(zip.errors), std::set<std::string>{"/vary/~1ground_motion~1amplitude_gal"});
  const ParsedSweep big = parse_sweep(
      sweep({{"/ground_motion/amplitude_gal", {1, 2, 3, 4}}, {"/geometry/angle_deg", {40, 41, 42}}}),
      SweepLimits{11});
  ASSERT_EQ(pointers(big.errors), std::set<std::string>{"/vary"});
  EXPECT_NE(big.errors[0].message.find("12 members; at most 11"), std::string::npos);
  EXPECT_TRUE(parse_sweep(json::array(), {}).errors.size() == 1);
}

// A stand-in parser: an angle over 60 degrees is an error at /geometry/angle_deg, a missing
// material an error at /material, and the sweep's tag "bad" one at its tag.
ParsedScenario fake_parse(const json& scenario) {
  ParsedScenario parsed;
  if (scenario["geometry"]["angle_deg"].get<double>() > 60) {
    parsed.errors.push_back({"/geometry/angle_deg", "must be at most 60"});
  }
  if (!scenario.contains("material")) parsed.errors.push_back({"/material", "required"});
  if (scenario["tags"].contains("bad")) parsed.errors.push_back({"/tags/bad", "bad tag"});
  return parsed;
}

TEST(Sweep, MemberErrorsAreListedOnceWithTheMembersTheyConcern) {
  const ParsedSweep parsed = parse_sweep(
      sweep({{"/geometry/angle_deg", {40, 70}}, {"/ground_motion/amplitude_gal", {1, 2}}},
            {{"tags", {{"bad", "x"}}}}),
      {});
  ASSERT_TRUE(parsed.errors.empty());
  std::vector<ParsedScenario> members;
  const std::vector<MemberError> errors = validate_members(parsed, fake_parse, members);
  ASSERT_EQ(members.size(), 4u);
  ASSERT_EQ(errors.size(), 3u);
  // In first-found order: member 0's /material and /tags/bad, then member 2's angle.
  EXPECT_EQ(errors[0].pointer, "/scenario/material");
  EXPECT_EQ(errors[0].members, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(errors[1].pointer, "/tags/bad");  // the sweep's own tag, not the scenario's
  EXPECT_EQ(errors[2].pointer, "/vary/~1geometry~1angle_deg/1");  // the value 70
  EXPECT_EQ(errors[2].members, (std::vector<int>{2, 3}));
  const json listed = member_errors_to_json(errors);
  EXPECT_EQ(listed[2]["members"], json({2, 3}));
}

TEST(Sweep, MembersFollowTheOrderTheDocumentWroteTheFieldsIn) {
  const std::string text = R"({"scenario": {"geometry": {"angle_deg": 45}, "z": 0, "a": 0},
                               "vary": {"/z": [1, 2], "/a": [3, 4]}})";
  const ParsedSweep parsed =
      parse_sweep(json::parse(text), {}, vary_order_of(text));
  ASSERT_TRUE(parsed.errors.empty());
  ASSERT_EQ(parsed.varied.size(), 2u);
  EXPECT_EQ(parsed.varied[0].pointer, "/z");  // as written, not sorted
  EXPECT_EQ(parsed.members[1].varied, json({{"/z", 1}, {"/a", 4}}));  // /a, last, fastest
  EXPECT_TRUE(vary_order_of("not json").empty());
}

TEST(Sweep, AFieldInsideAnotherVariedFieldIsRefused) {
  // Written in expansion order, /geometry would overwrite the angle a member says it has.
  const ParsedSweep parsed = parse_sweep(
      sweep({{"/geometry", {base_scenario()["geometry"]}}, {"/geometry/angle_deg", {40, 45}}}), {});
  EXPECT_EQ(pointers(parsed.errors), std::set<std::string>{"/vary/~1geometry~1angle_deg"});
  EXPECT_TRUE(parsed.members.empty());
  // A sibling that shares a prefix of characters is not inside it.
  const ParsedSweep siblings = parse_sweep(
      {{"scenario", {{"m", 1}, {"mm", 2}}}, {"vary", {{"/m", {1}}, {"/mm", {2}}}}}, {});
  EXPECT_TRUE(siblings.errors.empty());
}

TEST(Sweep, AScenarioNameOrTagsOfTheWrongTypeAreLeftToItsParser) {
  json odd = sweep({{"/geometry/angle_deg", {40}}}, {{"tags", {{"campaign", "c"}}}});
  odd["scenario"]["name"] = 5;
  odd["scenario"]["tags"] = "not an object";
  const ParsedSweep parsed = parse_sweep(odd, {});
  ASSERT_TRUE(parsed.errors.empty());
  EXPECT_EQ(parsed.name, "");
  EXPECT_EQ(parsed.members[0].scenario["tags"], "not an object");  // reported by the parser
}

TEST(Sweep, AMemberErrorPointsAtTheValueItCameFromEvenWhenValuesRepeat) {
  const ParsedSweep parsed = parse_sweep(sweep({{"/geometry/angle_deg", {70, 70}}}), {});
  std::vector<ParsedScenario> members;
  const std::vector<MemberError> errors = validate_members(parsed, fake_parse, members);
  std::set<std::string> at;
  for (const MemberError& e : errors) at.insert(e.pointer);
  EXPECT_TRUE(at.count("/vary/~1geometry~1angle_deg/0"));
  EXPECT_TRUE(at.count("/vary/~1geometry~1angle_deg/1"));
}

TEST(Sweep, PointerTokensEscapeTildeAndSlash) {
  EXPECT_EQ(pointer_token("a/b~c"), "/a~1b~0c");
}

}  // namespace
}  // namespace slopesph::api
