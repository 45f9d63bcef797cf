// Documents become the typed SI Scenario: unit conversions, defaults, record scaling, damping
// forms, and the normalized document.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "api/document_file.h"
#include "api/scenario_json.h"
#include "solver/damping.h"
#include "tests/api/scenario_test_support.h"

namespace slopesph::api {
namespace {

using nlohmann::json;
using testing::describe;

const std::string kSource = SLOPESPH_SOURCE_DIR;

Scenario parse_valid(const json& document) {
  const ParsedScenario p = parse_scenario(document);
  EXPECT_TRUE(p.errors.empty()) << describe(p);
  return p.scenario.value_or(Scenario{});
}

json example(const std::string& name) {
  const DocumentFile file = read_document_file(kSource + "/examples/" + name);
  EXPECT_EQ(file.error, "");
  return file.document;
}

TEST(ScenarioBinding, SeedExampleInSiUnits) {
  const json doc = example("seed-600gal.json");
  const Scenario s = parse_valid(doc);
  EXPECT_EQ(s.name, "seed-600gal");
  EXPECT_EQ(s.geometry.type, Geometry::Type::slope);
  EXPECT_DOUBLE_EQ(s.geometry.slope.height, doc.at("geometry").at("height_m").get<double>());
  EXPECT_DOUBLE_EQ(s.geometry.slope.face_angle,
                   degrees_to_radians(doc.at("geometry").at("angle_deg").get<double>()));
  EXPECT_DOUBLE_EQ(s.materials[0].youngs_modulus,
                   doc.at("material").at("youngs_modulus_pa").get<double>());
  EXPECT_DOUBLE_EQ(
      s.materials[0].friction_angle_peak,
      degrees_to_radians(doc.at("material").at("friction_angle_peak_deg").get<double>()));
  EXPECT_DOUBLE_EQ(
      s.materials[0].friction_angle_residual,
      degrees_to_radians(doc.at("material").at("friction_angle_residual_deg").get<double>()));
  EXPECT_DOUBLE_EQ(s.discretization.particle_spacing,
                   doc.at("discretization").at("particle_spacing_m").get<double>());
  EXPECT_EQ(s.discretization.side_boundary, SideBoundary::roller);
  EXPECT_EQ(s.ground_motion.type, GroundMotion::Type::sine);
  EXPECT_DOUBLE_EQ(s.ground_motion.amplitude,
                   doc.at("ground_motion").at("amplitude_gal").get<double>() * kGal);
  EXPECT_DOUBLE_EQ(s.ground_motion.frequency,
                   doc.at("ground_motion").at("frequency_hz").get<double>());
  EXPECT_DOUBLE_EQ(s.artificial_viscosity.alpha,
                   doc.at("artificial_viscosity").at("alpha").get<double>());
  EXPECT_DOUBLE_EQ(s.artificial_viscosity.beta,
                   doc.at("artificial_viscosity").at("beta").get<double>());
  ASSERT_EQ(s.output.monitors.size(), doc.at("output").at("monitors").size());
  EXPECT_EQ(s.output.monitors[0].name, doc.at("output").at("monitors").at(0).at("name"));
  EXPECT_DOUBLE_EQ(s.output.monitors[0].position.x(),
                   doc.at("output").at("monitors").at(0).at("x_m").get<double>());
}

// The seed example restates the seed values, which are also the defaults of solver/scenario.h.
TEST(ScenarioBinding, EmptyDocumentGivesTheSeedDefaults) {
  const Scenario s = parse_valid(json::object());
  const Scenario seed;
  // Both sides compute the angles as degrees * pi / 180.
  EXPECT_NEAR(s.geometry.slope.face_angle, seed.geometry.slope.face_angle, 1e-9);
  EXPECT_NEAR(s.materials[0].friction_angle_peak, seed.materials[0].friction_angle_peak, 1e-9);
  EXPECT_DOUBLE_EQ(s.materials[0].cohesion_peak, seed.materials[0].cohesion_peak);
  EXPECT_DOUBLE_EQ(s.materials[0].poisson_ratio, seed.materials[0].poisson_ratio);
  EXPECT_DOUBLE_EQ(s.discretization.particle_spacing, seed.discretization.particle_spacing);
  EXPECT_EQ(s.discretization.boundary_layers, seed.discretization.boundary_layers);
  EXPECT_DOUBLE_EQ(s.gravity_loading.duration, seed.gravity_loading.duration);
  EXPECT_DOUBLE_EQ(s.gravity_loading.damping_ratio, seed.gravity_loading.damping_ratio);
  EXPECT_DOUBLE_EQ(s.ground_motion.amplitude, seed.ground_motion.amplitude);
  EXPECT_DOUBLE_EQ(s.ground_motion.duration, seed.ground_motion.duration);
  EXPECT_DOUBLE_EQ(s.damping.alpha, seed.damping.alpha);
  EXPECT_DOUBLE_EQ(s.damping.beta, seed.damping.beta);
  EXPECT_DOUBLE_EQ(s.artificial_viscosity.alpha, seed.artificial_viscosity.alpha);
  EXPECT_DOUBLE_EQ(s.time_integration.cfl, seed.time_integration.cfl);
  EXPECT_DOUBLE_EQ(s.output.frame_interval, seed.output.frame_interval);
  ASSERT_EQ(s.output.monitors.size(), 1u);  // the default "crest" monitor
  EXPECT_EQ(s.output.monitors[0].name, "crest");
}

TEST(ScenarioBinding, NormalizedDocumentHasEveryDefaultAndParsesToItself) {
  const ParsedScenario p = parse_scenario(json::object());
  const json& n = p.normalized;
  EXPECT_EQ(n.at("material").at("poisson_ratio"), 0.466);
  EXPECT_EQ(n.at("geometry").at("type"), "slope");
  EXPECT_EQ(n.at("ground_motion").at("type"), "sine");
  EXPECT_EQ(n.at("ground_motion").at("amplitude_gal"), 600);
  EXPECT_EQ(n.at("discretization").at("side_boundary"), "roller");
  EXPECT_EQ(n.at("output").at("monitors").at(0).at("name"), "crest");
  EXPECT_TRUE(n.contains("artificial_stress"));
  const ParsedScenario again = parse_scenario(n);
  EXPECT_TRUE(again.errors.empty()) << describe(again);
  EXPECT_EQ(again.normalized, n);
}

// The service stores a job's normalized document and runs it, and a checkpoint carries it: a
// document of several soils must read again as itself, without a default `material` beside its
// `materials` (which material_checks.h refuses).
TEST(ScenarioBinding, NormalizedDocumentOfSeveralSoilsParsesToItself) {
  const ParsedScenario p = parse_scenario(example("seed-600gal-2m-weak-layer.json"));
  ASSERT_TRUE(p.errors.empty()) << describe(p);
  EXPECT_FALSE(p.normalized.contains("material"));
  const ParsedScenario again = parse_scenario(p.normalized);
  EXPECT_TRUE(again.errors.empty()) << describe(again);
  EXPECT_EQ(again.normalized, p.normalized);
  ASSERT_TRUE(again.scenario.has_value());
  ASSERT_EQ(again.scenario->materials.size(), p.scenario->materials.size());
  for (std::size_t i = 0; i < p.scenario->materials.size(); ++i) {
    EXPECT_EQ(again.scenario->materials[i].name, p.scenario->materials[i].name);
    EXPECT_EQ(again.scenario->materials[i].cohesion_peak, p.scenario->materials[i].cohesion_peak);
  }
}

TEST(ScenarioBinding, RecordInGalIsScaledToTheTargetPeak) {
  const Scenario s = parse_valid(json::parse(R"({"ground_motion": {"type": "record",
      "time_step_s": 0.01, "acceleration_gal": [0, 100, -200, 50], "scale_to_pga_gal": 300}})"));
  EXPECT_EQ(s.ground_motion.type, GroundMotion::Type::record);
  EXPECT_DOUBLE_EQ(s.ground_motion.time_step, 0.01);
  const double factor = 300.0 / 200.0;
  const std::vector<double> given = {0, 100, -200, 50};
  ASSERT_EQ(s.ground_motion.acceleration.size(), given.size());
  for (std::size_t i = 0; i < given.size(); ++i)
    EXPECT_DOUBLE_EQ(s.ground_motion.acceleration[i], given[i] * kGal * factor) << i;
}

TEST(ScenarioBinding, RecordInGAndInSiUnscaled) {
  const Scenario in_g = parse_valid(json::parse(R"({"ground_motion": {"type": "record",
      "time_step_s": 0.02, "acceleration_g": [0.25, -0.5]}})"));
  EXPECT_DOUBLE_EQ(in_g.ground_motion.acceleration.at(0), 0.25 * kStandardGravity);
  EXPECT_DOUBLE_EQ(in_g.ground_motion.acceleration.at(1), -0.5 * kStandardGravity);
  const Scenario in_si = parse_valid(json::parse(R"({"ground_motion": {"type": "record",
      "time_step_s": 0.02, "acceleration_m_s2": [1.5, -2]}})"));
  EXPECT_EQ(in_si.ground_motion.acceleration, (std::vector<double>{1.5, -2.0}));
}

TEST(ScenarioBinding, KobeExampleKeepsTheRecordInGal) {
  const json doc = example("kobe-1995.json");
  const Scenario s = parse_valid(doc);
  const json& gal = doc.at("ground_motion").at("acceleration_gal");
  ASSERT_EQ(s.ground_motion.acceleration.size(), gal.size());
  for (std::size_t i = 0; i < gal.size(); i += 97)
    EXPECT_DOUBLE_EQ(s.ground_motion.acceleration[i], gal.at(i).get<double>() * kGal) << i;
}

TEST(ScenarioBinding, RayleighFromRatioOrCoefficients) {
  const Scenario ratio = parse_valid(
      json::parse(R"({"damping": {"rayleigh": {"ratio": 0.05, "frequencies_hz": [1, 10]}}})"));
  const RayleighDamping expected = rayleigh_from_ratio(0.05, 1.0, 10.0);
  EXPECT_DOUBLE_EQ(ratio.damping.alpha, expected.alpha);
  EXPECT_DOUBLE_EQ(ratio.damping.beta, expected.beta);
  const Scenario direct = parse_valid(
      json::parse(R"({"damping": {"rayleigh": {"alpha_per_s": 0.5, "beta_s": 0.001}}})"));
  EXPECT_DOUBLE_EQ(direct.damping.alpha, 0.5);
  EXPECT_DOUBLE_EQ(direct.damping.beta, 0.001);
  const ParsedScenario mixed =
      parse_scenario(json::parse(R"({"damping": {"rayleigh": {"ratio": 0.05, "beta_s": 0.1}}})"));
  EXPECT_FALSE(mixed.scenario);
}

TEST(ScenarioBinding, FreeFieldSides) {
  const ParsedScenario p = parse_scenario(
      json::parse(R"({"discretization": {"particle_spacing_m": 2, "side_boundary": "free_field"}})"));
  ASSERT_TRUE(p.scenario) << describe(p);
  EXPECT_EQ(p.scenario->discretization.side_boundary, SideBoundary::free_field);
  // A document without the key keeps today's rollers.
  const ParsedScenario q = parse_scenario(json::parse(R"({"discretization": {}})"));
  ASSERT_TRUE(q.scenario) << describe(q);
  EXPECT_EQ(q.scenario->discretization.side_boundary, SideBoundary::roller);
}

TEST(ScenarioBinding, PolygonPeriodicAndTags) {
  const ParsedScenario p = parse_scenario(json::parse(R"({
      "tags": {"site": "A-3", "owner": "geo"},
      "geometry": {"type": "polygon", "vertices_m": [[0, 0], [60, 0], [60, 20], [0, 20]]},
      "discretization": {"particle_spacing_m": 2, "side_boundary": "periodic"}})"));
  ASSERT_TRUE(p.scenario) << describe(p);
  EXPECT_EQ(p.scenario->geometry.type, Geometry::Type::polygon);
  ASSERT_EQ(p.scenario->geometry.vertices.size(), 4u);
  EXPECT_DOUBLE_EQ(p.scenario->geometry.vertices[2].x(), 60.0);
  EXPECT_EQ(p.scenario->discretization.side_boundary, SideBoundary::periodic);
  EXPECT_EQ(p.tags, (std::map<std::string, std::string>{{"site", "A-3"}, {"owner", "geo"}}));
  EXPECT_GT(p.estimate.soil_particles, 0);
}

TEST(ScenarioBinding, EstimateAsJson) {
  const ParsedScenario p = parse_scenario(json::parse(R"({"discretization":
      {"particle_spacing_m": 2}})"));
  ASSERT_TRUE(p.scenario);
  const json e = estimate_to_json(p.estimate);
  EXPECT_EQ(e["particles"], p.estimate.soil_particles + p.estimate.boundary_particles);
  EXPECT_EQ(e["steps"], p.estimate.gravity_steps + p.estimate.shaking_steps);
  EXPECT_DOUBLE_EQ(e["time_step_s"].get<double>(), p.estimate.time_step);
}

TEST(ScenarioBinding, CommittedSchemaIsTheOneTheDeclarationsWrite) {
  std::ifstream in(scenario_schema_path());
  ASSERT_TRUE(in) << scenario_schema_path();
  EXPECT_EQ(json::parse(in), scenario_schema())
      << "regenerate with: slopesph validate --schema > api/schema/scenario.schema.json";
}

TEST(ScenarioBinding, StrengthReductionExampleAndDefaults) {
  const Scenario s = parse_valid(example("strength-reduction/seed-soil-1m.json"));
  EXPECT_EQ(s.analysis, Analysis::strength_reduction);
  EXPECT_DOUBLE_EQ(s.strength_reduction.lowest_factor, 1.0);
  EXPECT_DOUBLE_EQ(s.strength_reduction.highest_factor, 2.0);
  EXPECT_DOUBLE_EQ(s.strength_reduction.factor_tolerance, 0.02);
  const Scenario d = parse_valid(json::object());
  EXPECT_EQ(d.analysis, Analysis::dynamic);  // omitted: the seed's run
  EXPECT_DOUBLE_EQ(d.strength_reduction.hold, StrengthReduction{}.hold);
  EXPECT_DOUBLE_EQ(d.strength_reduction.failure_displacement,
                   StrengthReduction{}.failure_displacement);
}

}  // namespace
}  // namespace slopesph::api
