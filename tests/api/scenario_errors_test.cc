// Every kind of error a scenario document can have, each located by its JSON Pointer, and all of
// them reported by one parse.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "api/json_text.h"
#include "api/scenario_json.h"
#include "solver/simulation.h"
#include "tests/api/scenario_test_support.h"

namespace slopesph::api {
namespace {

using nlohmann::json;
using testing::describe;
using ::testing::HasSubstr;
using testing::message_at;
using testing::pointers;

ParsedScenario parse(const char* text, const Limits& limits = {}) {
  return parse_scenario(json::parse(text), limits);
}

TEST(ScenarioErrors, WrongTypeNamesTheExpectedAndTheGivenType) {
  const ParsedScenario p = parse(R"({"material": {"poisson_ratio": "0.3"}})");
  EXPECT_FALSE(p.scenario);
  ASSERT_EQ(pointers(p), std::vector<std::string>{"/material/poisson_ratio"}) << describe(p);
  EXPECT_EQ(message_at(p, "/material/poisson_ratio"), "must be a number, got string \"0.3\"");
}

TEST(ScenarioErrors, WrongTypesOfObjectsListsAndIntegers) {
  const ParsedScenario p = parse(R"({"material": [], "output": {"monitors": {}},
                                     "discretization": {"boundary_layers": 3.5}, "name": 7})");
  EXPECT_THAT(message_at(p, "/material"), HasSubstr("must be an object"));
  EXPECT_THAT(message_at(p, "/output/monitors"), HasSubstr("must be an array"));
  EXPECT_THAT(message_at(p, "/discretization/boundary_layers"), HasSubstr("must be an integer"));
  EXPECT_THAT(message_at(p, "/name"), HasSubstr("must be a string"));
  EXPECT_EQ(p.errors.size(), 4u) << describe(p);
}

TEST(ScenarioErrors, NullIsAWrongTypeNotAnAbsentKey) {
  const ParsedScenario p = parse(R"({"material": null, "geometry": {"height_m": null}})");
  EXPECT_EQ(message_at(p, "/material"), "must be an object, got null");
  EXPECT_EQ(message_at(p, "/geometry/height_m"), "must be a number, got null");
  EXPECT_EQ(p.errors.size(), 2u) << describe(p);
}

TEST(ScenarioErrors, MissingRequiredKeys) {
  const ParsedScenario p = parse(R"({"geometry": {"type": "polygon"},
                                     "ground_motion": {"type": "record", "acceleration_gal": [0, 1]},
                                     "output": {"monitors": [{"x_m": 1, "y_m": 1}]}})");
  EXPECT_THAT(message_at(p, "/geometry/vertices_m"), HasSubstr("missing required key"));
  EXPECT_THAT(message_at(p, "/ground_motion/time_step_s"), HasSubstr("missing required key"));
  EXPECT_THAT(message_at(p, "/output/monitors/0/name"), HasSubstr("missing required key 'name'"));
  EXPECT_FALSE(p.scenario);
}

TEST(ScenarioErrors, OutOfRangeValuesQuoteTheRange) {
  const ParsedScenario p = parse(R"({"material": {"poisson_ratio": 0.5, "density_kg_m3": 0},
                                     "geometry": {"angle_deg": 90},
                                     "discretization": {"particle_spacing_m": -0.5}})");
  EXPECT_EQ(message_at(p, "/material/poisson_ratio"), "must be in (0, 0.5), got 0.5");
  EXPECT_THAT(message_at(p, "/material/density_kg_m3"), HasSubstr("got 0"));
  EXPECT_EQ(message_at(p, "/geometry/angle_deg"), "must be in (0, 90), got 90");
  EXPECT_THAT(message_at(p, "/discretization/particle_spacing_m"), HasSubstr("in (0, 100]"));
  EXPECT_EQ(p.errors.size(), 4u) << describe(p);
}

TEST(ScenarioErrors, UnknownKeysAtEveryDepth) {
  const ParsedScenario p = parse(R"({"colour": 1,
                                     "material": {"poisson": 0.3},
                                     "damping": {"rayleigh": {"ratio": 0.05, "mode": 1}},
                                     "output": {"monitors": [{"name": "a", "x_m": 70, "y_m": 50,
                                                              "z_m": 0}]},
                                     "tags": {"team": "geo"}})");
  EXPECT_THAT(pointers(p),
              ::testing::UnorderedElementsAre("/colour", "/material/poisson",
                                              "/damping/rayleigh/mode", "/output/monitors/0/z_m"))
      << describe(p);
  EXPECT_THAT(message_at(p, "/material/poisson"), HasSubstr("'poisson_ratio'"));
  EXPECT_THAT(message_at(p, "/colour"), HasSubstr("unknown key 'colour'"));
}

TEST(ScenarioErrors, UnknownKeysSuggestTheKeyMeant) {
  const ParsedScenario p = parse(R"({"geometry": {"height": 40}, "material": {"poison_ratio": 0.3},
                                     "output": {"zzz": 1}})");
  EXPECT_EQ(message_at(p, "/geometry/height"),
            "unknown key 'height' for type 'slope'; did you mean 'height_m'?");
  EXPECT_EQ(message_at(p, "/material/poison_ratio"),
            "unknown key 'poison_ratio'; did you mean 'poisson_ratio'?");
  EXPECT_THAT(message_at(p, "/output/zzz"), HasSubstr("expected one of 'frame_interval_s'"));
}

TEST(ScenarioErrors, UnknownKeyOfAnotherGroundMotionForm) {
  const ParsedScenario p = parse(R"({"ground_motion": {"type": "sine", "time_step_s": 0.01}})");
  EXPECT_THAT(message_at(p, "/ground_motion/time_step_s"), HasSubstr("for type 'sine'"));
  const ParsedScenario q = parse(R"({"ground_motion": {"type": "square"}})");
  EXPECT_EQ(message_at(q, "/ground_motion/type"),
            "must be one of 'sine', 'record', 'none', got string \"square\"");
}

TEST(ScenarioErrors, SideBoundaryIsAClosedSet) {
  const ParsedScenario p = parse(R"({"discretization": {"side_boundary": "open"}})");
  EXPECT_EQ(message_at(p, "/discretization/side_boundary"),
            "must be one of 'roller', 'periodic', 'free_field', got \"open\"");
}

TEST(ScenarioErrors, AnalysisIsAClosedSet) {
  const ParsedScenario p = parse(R"({"analysis": "limit_equilibrium"})");
  EXPECT_EQ(message_at(p, "/analysis"),
            "must be one of 'dynamic', 'strength_reduction', got \"limit_equilibrium\"");
}

TEST(ScenarioErrors, StrengthReductionRangeMustRise) {
  const ParsedScenario p = parse(R"({"analysis": "strength_reduction",
      "strength_reduction": {"lowest_factor": 2, "highest_factor": 1.5}})");
  EXPECT_EQ(message_at(p, "/strength_reduction/highest_factor"),
            "must be above lowest_factor (2), got 1.5");
}

// A tolerance below what doubles can halve to once made the bisection loop for ever.
TEST(ScenarioErrors, StrengthReductionToleranceFitsTheRange) {
  const ParsedScenario tiny = parse(R"({"analysis": "strength_reduction",
      "strength_reduction": {"factor_tolerance": 1e-300}})");
  EXPECT_EQ(message_at(tiny, "/strength_reduction/factor_tolerance"),
            "must be in [0.0001, 1], got 1e-300");
  const ParsedScenario wide = parse(R"({"analysis": "strength_reduction",
      "strength_reduction": {"lowest_factor": 1, "highest_factor": 1.01,
                             "factor_tolerance": 0.5}})");
  EXPECT_EQ(message_at(wide, "/strength_reduction/factor_tolerance"),
            "must be below highest_factor - lowest_factor (0.01), got 0.5: no trial would lie "
            "between them");
}

TEST(ScenarioErrors, StrengthReductionRefusesBoundariesThatActOnlyWhileShaking) {
  const ParsedScenario p = parse(R"({"analysis": "strength_reduction",
      "base": {"type": "compliant"}, "discretization": {"side_boundary": "free_field"}})");
  EXPECT_THAT(message_at(p, "/base/type"), HasSubstr("has no shaking"));
  EXPECT_THAT(message_at(p, "/discretization/side_boundary"), HasSubstr("has no shaking"));
  const ParsedScenario dynamic =
      parse(R"({"base": {"type": "compliant"}, "discretization": {"side_boundary": "free_field"}})");
  EXPECT_TRUE(dynamic.errors.empty()) << describe(dynamic);
}

TEST(ScenarioErrors, CrossingPolygonIsNotSimple) {
  const ParsedScenario p = parse(R"({"geometry": {"type": "polygon",
                                     "vertices_m": [[0, 0], [40, 20], [40, 0], [0, 20]]}})");
  EXPECT_EQ(pointers(p), std::vector<std::string>{"/geometry/vertices_m"}) << describe(p);
  EXPECT_THAT(message_at(p, "/geometry/vertices_m"), HasSubstr("not a simple polygon"));
}

TEST(ScenarioErrors, MalformedPointsAreLocatedByIndex) {
  const ParsedScenario p = parse(R"({"geometry": {"type": "polygon",
                                     "vertices_m": [[0, 0], [10, 0, 3], [10, "a"], [0, 10]]}})");
  EXPECT_THAT(message_at(p, "/geometry/vertices_m/1"), HasSubstr("point [x, y]"));
  EXPECT_THAT(message_at(p, "/geometry/vertices_m/2"), HasSubstr("point [x, y]"));
}

TEST(ScenarioErrors, RecordNeedsExactlyOneAccelerationList) {
  const ParsedScenario both = parse(R"({"ground_motion": {"type": "record", "time_step_s": 0.01,
                                        "acceleration_gal": [0, 1], "acceleration_g": [0, 1]}})");
  EXPECT_THAT(message_at(both, "/ground_motion/acceleration_g"), HasSubstr("give only one of"));
  const ParsedScenario none =
      parse(R"({"ground_motion": {"type": "record", "time_step_s": 0.01}})");
  EXPECT_THAT(message_at(none, "/ground_motion"), HasSubstr("needs exactly one of"));
}

// A record's values are bounded at 1e4 gal (about 10 g, two and a half times the largest ever
// recorded: api/scenario_fields_run.cc) in the record's own unit, each out-of-range value at its
// index; the bound itself is taken.
TEST(ScenarioErrors, RecordValuesAreBoundedInTheirUnit) {
  const ParsedScenario gal = parse(R"({"ground_motion": {"type": "record", "time_step_s": 0.01,
                                       "acceleration_gal": [0, 1e30, -1e4, 10000.5]}})");
  EXPECT_EQ(pointers(gal), (std::vector<std::string>{"/ground_motion/acceleration_gal/1",
                                                     "/ground_motion/acceleration_gal/3"}))
      << describe(gal);
  EXPECT_EQ(message_at(gal, "/ground_motion/acceleration_gal/1"),
            "must be in [-10000, 10000], got 1e+30");
  const ParsedScenario m_s2 = parse(R"({"ground_motion": {"type": "record", "time_step_s": 0.01,
                                        "acceleration_m_s2": [0, -100, 100.5]}})");
  EXPECT_EQ(pointers(m_s2), std::vector<std::string>{"/ground_motion/acceleration_m_s2/2"})
      << describe(m_s2);
  // 1e4 gal is 10.197 g: 10.19 is taken, 10.2 is not.
  const ParsedScenario g = parse(R"({"ground_motion": {"type": "record", "time_step_s": 0.01,
                                     "acceleration_g": [10.19, -10.2]}})");
  EXPECT_EQ(pointers(g), std::vector<std::string>{"/ground_motion/acceleration_g/1"})
      << describe(g);
}

// A number too large for a double is not JSON the parser takes (json_text.cc), and JSON has no
// NaN nor Infinity: a record cannot carry a non-finite value.
TEST(ScenarioErrors, RecordValuesCannotBeNonFinite) {
  for (const char* value : {"1e999", "NaN", "Infinity", "-Infinity"}) {
    const std::string text = std::string(R"({"ground_motion": {"type": "record",
        "time_step_s": 0.01, "acceleration_gal": [0, )") + value + "]}}";
    const ParsedText parsed = parse_json_text(text);
    EXPECT_FALSE(parsed.document) << value;
    EXPECT_NE(parsed.error, "") << value;
  }
}

TEST(ScenarioErrors, FieldsThatContradictEachOther) {
  const ParsedScenario p = parse(R"({"material": {"cohesion_residual_pa": 2e5},
                                     "ground_motion": {"duration_s": 3, "ramp_s": 2},
                                     "damping": {"rayleigh": {"frequencies_hz": [10, 1]}}})");
  EXPECT_THAT(message_at(p, "/material/cohesion_residual_pa"), HasSubstr("cohesion_peak_pa"));
  EXPECT_THAT(message_at(p, "/ground_motion/ramp_s"), HasSubstr("half of duration_s"));
  EXPECT_THAT(message_at(p, "/damping/rayleigh/frequencies_hz"), HasSubstr("f1 < f2"));
}

TEST(ScenarioErrors, MonitorOutsideTheSoilAndRepeatedNames) {
  const ParsedScenario p = parse(R"({"output": {"monitors": [{"name": "a", "x_m": 70, "y_m": 50},
                                                            {"name": "a", "x_m": 5, "y_m": 45}]}})");
  EXPECT_THAT(message_at(p, "/output/monitors/1/name"), HasSubstr("repeats"));
  EXPECT_THAT(message_at(p, "/output/monitors/1"), HasSubstr("outside the soil"));
  EXPECT_EQ(p.errors.size(), 2u) << describe(p);
}

TEST(ScenarioErrors, ParticleBudgetQuotesTheEstimate) {
  const ParsedScenario fits = parse(R"({"discretization": {"particle_spacing_m": 2}})");
  ASSERT_TRUE(fits.scenario) << describe(fits);
  const Estimate e = estimate(*fits.scenario);
  const long particles = e.soil_particles + e.boundary_particles;

  const ParsedScenario p = parse(R"({"discretization": {"particle_spacing_m": 2}})",
                                 Limits{.max_particles = particles - 1});
  EXPECT_FALSE(p.scenario);
  EXPECT_THAT(message_at(p, "/discretization/particle_spacing_m"),
              HasSubstr("about " + std::to_string(particles) + " particles"));
  EXPECT_THAT(message_at(p, "/discretization/particle_spacing_m"),
              HasSubstr("limit of " + std::to_string(particles - 1)));
  EXPECT_TRUE(
      parse(R"({"discretization": {"particle_spacing_m": 2}})", Limits{.max_particles = particles})
          .scenario);
}

TEST(ScenarioErrors, StepBudgetQuotesTheEstimate) {
  const ParsedScenario fits = parse(R"({"discretization": {"particle_spacing_m": 2}})");
  ASSERT_TRUE(fits.scenario);
  const Estimate e = estimate(*fits.scenario);
  const long steps = e.gravity_steps + e.shaking_steps;
  const ParsedScenario p =
      parse(R"({"discretization": {"particle_spacing_m": 2}})", Limits{.max_steps = steps - 1});
  ASSERT_EQ(p.errors.size(), 1u) << describe(p);
  EXPECT_THAT(p.errors[0].message, HasSubstr("about " + std::to_string(steps) + " time steps"));
}

// Far over both budgets: refused from floating-point counts, which cannot overflow.
TEST(ScenarioErrors, HugeModelsAreRefusedWithoutOverflow) {
  const ParsedScenario p = parse(R"({"discretization": {"particle_spacing_m": 1e-6}})");
  EXPECT_FALSE(p.scenario);
  EXPECT_THAT(message_at(p, "/discretization/particle_spacing_m"), HasSubstr("e+15 particles"));
  EXPECT_THAT(message_at(p, ""), HasSubstr("time steps, above the limit of 20000000"));
  const ParsedScenario q = parse(R"({"discretization": {"particle_spacing_m": 1e-200}})");
  EXPECT_THAT(message_at(q, "/discretization/particle_spacing_m"),
              HasSubstr("more than 1e+308 particles"));
}

// A thin sliver across a huge bounding box: cheap by area, too costly to count on the lattice.
TEST(ScenarioErrors, ModelsTooCostlyToCountAreRefused) {
  const ParsedScenario p = parse(R"({"geometry": {"type": "polygon",
      "vertices_m": [[0, 0], [10000, 9999], [10000, 10000]]}, "output": {"monitors": []}})");
  EXPECT_THAT(message_at(p, "/discretization/particle_spacing_m"), HasSubstr("too large"));
}

TEST(ScenarioErrors, PolygonCoordinatesAreBounded) {
  const ParsedScenario p = parse(R"({"geometry": {"type": "polygon",
                                     "vertices_m": [[0, 0], [1e300, 0], [0, -2e4]]}})");
  EXPECT_EQ(pointers(p),
            (std::vector<std::string>{"/geometry/vertices_m/1/0", "/geometry/vertices_m/2/1"}))
      << describe(p);
}

TEST(ScenarioErrors, EveryErrorIsReportedAtOnce) {
  const ParsedScenario p = parse(R"({"name": "", "material": {"poisson_ratio": 1},
                                     "discretization": {"particle_spacing_m": "fine"},
                                     "ground_motion": {"amplitude_gal": -1, "wobble": 2},
                                     "time_integration": {"cfl": 0},
                                     "extra": null})");
  EXPECT_THAT(pointers(p), ::testing::UnorderedElementsAre(
                               "/name", "/material/poisson_ratio",
                               "/discretization/particle_spacing_m", "/ground_motion/amplitude_gal",
                               "/ground_motion/wobble", "/time_integration/cfl", "/extra"))
      << describe(p);
  EXPECT_FALSE(p.scenario);
}

TEST(ScenarioErrors, DocumentThatIsNotAnObject) {
  const ParsedScenario p = parse_scenario(json::array({1, 2}));
  ASSERT_EQ(pointers(p), std::vector<std::string>{""});
  EXPECT_THAT(p.errors[0].message, HasSubstr("must be a JSON object"));
}

TEST(ScenarioErrors, PointerTokensAreEscaped) {
  const ParsedScenario p = parse(R"({"a/b~c": 1})");
  EXPECT_EQ(pointers(p), std::vector<std::string>{"/a~1b~0c"});
}

TEST(ScenarioErrors, ErrorsAsJson) {
  const json list = errors_to_json({{"/x", "bad"}, {"", "worse"}});
  EXPECT_EQ(list, json::parse(R"([{"pointer": "/x", "message": "bad"},
                                  {"pointer": "", "message": "worse"}])"));
}

}  // namespace
}  // namespace slopesph::api
