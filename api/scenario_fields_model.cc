// The model half of the scenario document: geometry, soil, particles, gravity loading.
// Defaults: seed paper Table 1 (soil), Figure 2 (slope), section 3 (particles, gravity loading).
#include "api/scenario_fields.h"

namespace slopesph::api {

using namespace spec;

namespace {

constexpr double kMaxLength = 1.0e4;  // m: a bound on sizes that keeps arithmetic far from overflow

}  // namespace

const VariantSpec& geometry_spec() {
  static const VariantSpec
      spec{.discriminator = "type",
           .forms = {
               {.name = "slope",
                .object = {.doc = "Parametric slope of seed Figure 2: a rigid base at y = 0, a toe "
                                  "platform, a straight face and a crest platform.",
                           .fields =
                               {
                                   number(
                                       "height_m", "m", 40, open_closed(0, kMaxLength),
                                       "Height of the face, crest above toe.",
                                       [](Scenario& s, double v) { s.geometry.slope.height = v; }),
                                   number("angle_deg", "deg", 45, open(0, 90),
                                          "Angle of the face from the horizontal.",
                                          [](Scenario& s, double v) {
                                            s.geometry.slope.face_angle = v;
                                          }),
                                   number("crest_width_m", "m", 30, open_closed(0, kMaxLength),
                                          "Length of the crest platform behind the crest edge.",
                                          [](Scenario& s, double v) {
                                            s.geometry.slope.crest_width = v;
                                          }),
                                   number("toe_width_m", "m", 30, open_closed(0, kMaxLength),
                                          "Length of the toe platform in front of the toe.",
                                          [](Scenario& s, double v) {
                                            s.geometry.slope.toe_width = v;
                                          }),
                                   number("foundation_depth_m", "m", 10, open_closed(0, kMaxLength),
                                          "Thickness of soil under the toe platform, above the "
                                          "rigid base.",
                                          [](Scenario& s, double v) {
                                            s.geometry.slope.foundation_depth = v;
                                          }),
                               }},
                .select = [](Scenario& s) { s.geometry.type = Geometry::Type::slope; }},
               {.name = "polygon",
                .object = {.doc =
                               "General soil outline; the rigid base lies under its lowest point.",
                           .fields = {required(Field{
                               .key = "vertices_m",
                               .kind = Kind::point_list,
                               .unit = "m",
                               .range = closed(-kMaxLength, kMaxLength),
                               .size = {3, 1000},
                               .doc = "Vertices [x, y] of a simple polygon (no crossing edges), in "
                                      "either orientation.",
                               .sink =
                                   [](Scenario& s, const json& v) {
                                     s.geometry.vertices.clear();
                                     for (const json& p : v)
                                       s.geometry.vertices.emplace_back(p[0].get<double>(),
                                                                        p[1].get<double>());
                                   }})}},
                .select = [](Scenario& s) { s.geometry.type = Geometry::Type::polygon; }},
           }};
  return spec;
}

const ObjectSpec& discretization_spec() {
  static const ObjectSpec spec{
      .doc = "Regular particle lattice (seed Figure 3) and the rigid base beneath it.",
      .fields = {
          number("particle_spacing_m", "m", 0.5, open_closed(0, 100),
                 "Distance dp between neighbouring particles (the seed uses 0.5, 1.0 and 2.0 m).",
                 [](Scenario& s, double v) { s.discretization.particle_spacing = v; }),
          number("smoothing_length_ratio", "", 1.2, closed(1.0, 2.5),
                 "Smoothing length h over the particle spacing; the kernel reaches 2h.",
                 [](Scenario& s, double v) { s.discretization.smoothing_length_ratio = v; }),
          integer(
              "boundary_layers", 3, closed(1, 10),
              "Rows of fixed particles that form the rigid base; together at least as thick "
              "as the kernel support 2h.",
              [](Scenario& s, long v) { s.discretization.boundary_layers = static_cast<int>(v); }),
          choice("side_boundary", "roller", {"roller", "periodic", "free_field"},
                 "Side walls: \"roller\" (seed Figure 2: no horizontal displacement), "
                 "\"periodic\" (the model repeats sideways, for level-ground checks) or "
                 "\"free_field\" (rollers during gravity loading; while shaking, the ground "
                 "beside the slope responds as a level site: a 1D free-field soil column at "
                 "each side, tied to the side columns by dashpots and by its stress and motion).",
                 [](Scenario& s, const std::string& v) {
                   s.discretization.side_boundary =
                       v == "periodic"     ? SideBoundary::periodic
                       : v == "free_field" ? SideBoundary::free_field
                                           : SideBoundary::roller;
                 }),
      }};
  return spec;
}

const ObjectSpec& gravity_loading_spec() {
  static const ObjectSpec spec{
      .doc =
          "Initial stress by gravity ramped up as a quarter sine over duration_s (seed eq. 18, "
          "validation.md section 8) with the velocity damping (xi/dt) v of seed eq. 19.",
      .fields = {
          number("duration_s", "s", 5.0, open_closed(0, 1000), "Duration T of the ramp.",
                 [](Scenario& s, double v) { s.gravity_loading.duration = v; }),
          number("damping_ratio", "", 0.005, half_open(0, 1),
                 "Velocity damping coefficient xi during loading (Bui et al. 2010: 0.001-0.005).",
                 [](Scenario& s, double v) { s.gravity_loading.damping_ratio = v; }),
          number("gravity_m_s2", "m_s2", kStandardGravity, open_closed(0, 100),
                 "Gravitational acceleration g.",
                 [](Scenario& s, double v) { s.gravity_loading.gravity = v; }),
      }};
  return spec;
}

const ObjectSpec& scenario_spec() {
  static const ObjectSpec spec{
      .doc =
          "A SlopeSPH scenario: one 2D plane-strain SPH simulation of a slope, gravity loading "
          "then base shaking. Every key with a dimension carries its unit in its name; every "
          "key may be omitted and then takes the seed paper's value.",
      .fields = {
          text("name", "scenario", {1, 200}, "", "Name of the scenario, for people and results.",
               [](Scenario& s, const std::string& v) { s.name = v; }),
          Field{.key = "tags",
                .kind = Kind::string_map,
                .default_value = json::object(),
                .size = {0, 32},
                .pattern = "^[A-Za-z0-9_.:-]{1,64}$",
                .doc = "Free labels (string -> string) that travel with the job, for filtering."},
          variant("geometry", geometry_spec(), nullptr, "Outline of the soil."),
          object("material", material_spec(), "The soil, when there is one."),
          materials_field(),
          material_zones_field(),
          water_table_field(),
          object("discretization", discretization_spec(), "Particles."),
          variant("base", base_spec(), nullptr, "The base during shaking: rigid or compliant."),
          object("gravity_loading", gravity_loading_spec(), "Stage 1: gravity loading."),
          variant("ground_motion", ground_motion_spec(), nullptr,
                  "Stage 2: horizontal acceleration of the rigid base."),
          object("damping", damping_spec(), "Damping during shaking."),
          object("artificial_viscosity", artificial_viscosity_spec(),
                 "Monaghan (1989) artificial viscosity (seed eqs. 12-14)."),
          object("artificial_stress", artificial_stress_spec(),
                 "Artificial stress against the tensile instability (Gray, Monaghan & Swift "
                 "2001)."),
          object("time_integration", time_integration_spec(), "Leapfrog (seed eqs. 15-16)."),
          object("output", output_spec(), "What the run records."),
          choice("analysis", "dynamic", {"dynamic", "strength_reduction"},
                 "What the run computes: \"dynamic\" (gravity loading, then the ground motion) "
                 "or \"strength_reduction\" (the factor of safety: gravity loading with c and "
                 "tan(phi) divided by trial factors, found by bisection; no shaking; "
                 "docs/results-format.md).",
                 [](Scenario& s, const std::string& v) {
                   s.analysis = v == "strength_reduction" ? Analysis::strength_reduction
                                                          : Analysis::dynamic;
                 }),
          object("strength_reduction", strength_reduction_spec(),
                 "The factor-of-safety search of analysis \"strength_reduction\"; unused "
                 "otherwise."),
      }};
  return spec;
}

}  // namespace slopesph::api
