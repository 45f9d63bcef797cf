// The base of the contract (`base`, `ground_motion.motion_at`; issue 17 item 4): a rigid base by
// default, a compliant one with its half-space, and the combinations refused.
#include <cmath>

#include <gtest/gtest.h>

#include "tests/api/scenario_test_support.h"

namespace slopesph::api {
namespace {

using nlohmann::json;
using testing::describe;
using testing::message_at;

TEST(BaseContract, ADocumentWithoutABaseKeepsTheRigidBaseAndAnOutcropMotion) {
  const ParsedScenario parsed = parse_scenario(json::object());
  ASSERT_TRUE(parsed.scenario) << describe(parsed);
  EXPECT_EQ(parsed.scenario->base.type, BaseBoundary::Type::rigid);
  EXPECT_TRUE(std::isnan(parsed.scenario->base.youngs_modulus));  // absent: the soil's
  EXPECT_EQ(parsed.scenario->ground_motion.motion_at, GroundMotion::RecordedAt::outcrop);
}

TEST(BaseContract, ACompliantBaseBindsItsHalfSpaceInSi) {
  const ParsedScenario parsed = parse_scenario(json::parse(R"({
    "base": {"type": "compliant", "density_kg_m3": 2200, "youngs_modulus_pa": 4e9,
             "poisson_ratio": 0.3},
    "ground_motion": {"type": "record", "time_step_s": 0.01, "acceleration_gal": [0, 10, 0],
                      "motion_at": "outcrop"}
  })"));
  ASSERT_TRUE(parsed.scenario) << describe(parsed);
  const BaseBoundary& b = parsed.scenario->base;
  EXPECT_EQ(b.type, BaseBoundary::Type::compliant);
  EXPECT_DOUBLE_EQ(b.density, 2200.0);
  EXPECT_DOUBLE_EQ(b.youngs_modulus, 4e9);
  EXPECT_DOUBLE_EQ(b.poisson_ratio, 0.3);
}

TEST(BaseContract, ARigidBaseTakesAWithinMotion) {
  const ParsedScenario parsed =
      parse_scenario(json::parse(R"({"ground_motion": {"type": "sine", "motion_at": "within"}})"));
  ASSERT_TRUE(parsed.scenario) << describe(parsed);
  EXPECT_EQ(parsed.scenario->ground_motion.motion_at, GroundMotion::RecordedAt::within);
}

TEST(BaseContract, ACompliantBaseRefusesAWithinMotion) {
  const ParsedScenario parsed = parse_scenario(json::parse(
      R"({"base": {"type": "compliant"}, "ground_motion": {"type": "sine", "motion_at": "within"}})"));
  EXPECT_FALSE(parsed.scenario);
  EXPECT_NE(message_at(parsed, "/ground_motion/motion_at").find("deconvolution"),
            std::string::npos)
      << describe(parsed);
}

TEST(BaseContract, ACompliantBaseRefusesAHalfSpaceSofterThanTheSoil) {
  // The seed soil's E is 3.89e8 Pa: a half-space of the same density with a tenth of it.
  const ParsedScenario parsed = parse_scenario(
      json::parse(R"({"base": {"type": "compliant", "youngs_modulus_pa": 3.89e7}})"));
  EXPECT_FALSE(parsed.scenario);
  EXPECT_NE(message_at(parsed, "/base").find("softer"), std::string::npos) << describe(parsed);
}

// Under a water table the soil on the base is saturated, and heavier: a half-space of its dry
// density is softer than it (a run under it went unstable as soon as the shaking began).
TEST(BaseContract, ACompliantBaseUnderAWaterTableIsCheckedAgainstTheSaturatedSoil) {
  const json dry_half_space = json::parse(R"({
    "base": {"type": "compliant", "density_kg_m3": 1610},
    "material": {"density_kg_m3": 1610, "saturated_density_kg_m3": 2000}})");
  EXPECT_TRUE(parse_scenario(dry_half_space).scenario) << "dry ground: as heavy as the soil";
  json wet = dry_half_space;
  wet["water_table"] = {{"vertices_m", {{0, 5}, {200, 5}}}};
  const ParsedScenario refused = parse_scenario(wet);
  EXPECT_FALSE(refused.scenario);
  EXPECT_NE(message_at(refused, "/base").find("(dry and saturated)"), std::string::npos)
      << describe(refused);
  wet["base"].erase("density_kg_m3");  // the default: the density of the soil on each column
  const ParsedScenario by_default = parse_scenario(wet);
  EXPECT_TRUE(by_default.scenario) << describe(by_default);
}

TEST(BaseContract, BadBaseValuesAreReportedAtTheirPointers) {
  const ParsedScenario parsed = parse_scenario(json::parse(R"({
    "base": {"type": "compliant", "density_kg_m3": -1, "poisson_ratio": 0.5,
             "shear_wave_speed": 3},
    "ground_motion": {"type": "sine", "motion_at": "bedrock"}
  })"));
  EXPECT_FALSE(parsed.scenario);
  for (const char* pointer : {"/base/density_kg_m3", "/base/poisson_ratio",
                              "/base/shear_wave_speed", "/ground_motion/motion_at"})
    EXPECT_NE(message_at(parsed, pointer), "") << pointer << ": " << describe(parsed);
}

// `base` is a variant on its type, as geometry and ground_motion are: a type that names no form
// is reported, and the keys of the unknown form are not walked.
TEST(BaseContract, AnUnknownBaseTypeIsReportedWithTheOtherErrors) {
  const ParsedScenario parsed = parse_scenario(json::parse(R"({
    "base": {"type": "elastic", "density_kg_m3": -1},
    "ground_motion": {"type": "sine", "motion_at": "bedrock"}
  })"));
  EXPECT_FALSE(parsed.scenario);
  EXPECT_EQ(message_at(parsed, "/base/type"),
            "must be one of 'rigid', 'compliant', got string \"elastic\"")
      << describe(parsed);
  EXPECT_NE(message_at(parsed, "/ground_motion/motion_at"), "") << describe(parsed);
}

// The half-space keys describe the ground under a compliant base; a rigid base never reads them
// (solver/compliant_base.cc), so a document giving them with "rigid" is refused at each key.
TEST(BaseContract, ARigidBaseRefusesTheHalfSpaceKeys) {
  for (const char* base : {R"({"type": "rigid", "youngs_modulus_pa": 4e9, "poisson_ratio": 0.3,
                                "density_kg_m3": 2200})",
                           R"({"youngs_modulus_pa": 4e9, "poisson_ratio": 0.3,
                               "density_kg_m3": 2200})"}) {
    json document = json::object();
    document["base"] = json::parse(base);
    const ParsedScenario parsed = parse_scenario(document);
    EXPECT_FALSE(parsed.scenario) << base;
    for (const char* key : {"youngs_modulus_pa", "poisson_ratio", "density_kg_m3"})
      EXPECT_EQ(message_at(parsed, std::string("/base/") + key),
                std::string("key '") + key +
                    "' is not used for type 'rigid': it is only meaningful with type 'compliant'")
          << describe(parsed);
  }
}

// The same rule for every variant: a key of another form names the form it belongs to.
TEST(BaseContract, AKeyOfAnotherGroundMotionFormNamesItsForm) {
  const ParsedScenario parsed = parse_scenario(json::parse(
      R"({"ground_motion": {"type": "record", "time_step_s": 0.01,
                            "acceleration_gal": [0, 1], "amplitude_gal": 600}})"));
  EXPECT_FALSE(parsed.scenario);
  EXPECT_EQ(message_at(parsed, "/ground_motion/amplitude_gal"),
            "key 'amplitude_gal' is not used for type 'record': it is only meaningful with "
            "type 'sine'")
      << describe(parsed);
}

}  // namespace
}  // namespace slopesph::api
