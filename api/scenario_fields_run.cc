// The run half of the scenario document: base shaking, damping, SPH stabilisation, time step,
// output. Defaults: seed section 3 (1.2 Hz sine, 600 gal) and solver/scenario.h.
#include <algorithm>
#include <cmath>
#include <limits>

#include "api/landmarks.h"
#include "api/scenario_fields.h"
#include "solver/damping.h"

namespace slopesph::api {

using namespace spec;

namespace {

constexpr double kMaxDuration = 1.0e4;  // s

// The largest base acceleration the contract takes, in gal (about 10.2 g), for a sine's amplitude,
// a record's values and a record's target peak alike. Why this bound: the largest accelerations
// ever recorded are about 4 g (2008 Iwate-Miyagi Nairiku, station IWTH25: 4022 gal combined, 3866
// gal vertical; 2011 Tohoku, K-NET Tsukidate: 2933 gal), so 1e4 gal is two and a half times any
// record on file and far above any design motion; a value beyond it is a unit slip (m/s^2 given as
// gal twice over, counts instead of gal) or a corrupt file, and 1e30 gal would overflow the energy
// account (kinetic energy ~ a^2 t^2) to infinity within a step.
constexpr double kMaxAccelerationGal = 1.0e4;

// The same bound in a record's unit (gal, g or m/s^2).
Range acceleration_range(const std::string& unit) {
  const double bound = kMaxAccelerationGal * find_unit("gal").to_si / find_unit(unit).to_si;
  return closed(-bound, bound);
}

Field acceleration_list(std::string unit, std::string what) {
  return Field{.key = "acceleration_" + unit,
               .kind = Kind::number_list,
               .unit = unit,
               .range = acceleration_range(unit),
               .size = {2, 1'000'000},
               .doc = "Recorded horizontal base acceleration in " + what +
                      ", one value per time_step_s from t = 0, each within +-1e4 gal (about "
                      "10 g, two and a half times the largest acceleration ever recorded); give "
                      "exactly one of acceleration_gal, acceleration_g, acceleration_m_s2."};
}

// Record: the one acceleration list given, in m/s^2, optionally scaled to a target peak.
void bind_record(Scenario& s, const json& si) {
  GroundMotion& motion = s.ground_motion;
  motion.time_step = si.value("time_step_s", motion.time_step);
  for (const char* key : {"acceleration_gal", "acceleration_g", "acceleration_m_s2"})
    if (si.contains(key)) motion.acceleration = si.at(key).get<std::vector<double>>();
  if (!si.contains("scale_to_pga_gal")) return;
  double peak = 0.0;
  for (const double a : motion.acceleration) peak = std::max(peak, std::abs(a));
  if (peak <= 0.0) return;  // reported by scenario_checks.cc
  const double factor = si.at("scale_to_pga_gal").get<double>() / peak;
  for (double& a : motion.acceleration) a *= factor;
}

void bind_rayleigh_ratio(Scenario& s, const json& si) {
  const std::vector<double> f = si.at("frequencies_hz").get<std::vector<double>>();
  s.damping = rayleigh_from_ratio(si.at("ratio").get<double>(), f.at(0), f.at(1));
}

}  // namespace

const VariantSpec& ground_motion_spec() {
  static const VariantSpec
      spec{.discriminator = "type",
           .forms =
               {
                   {.name = "sine",
                    .object = {.doc = "Sine with a linear ramp in and out (seed Figure 5).",
                               .fields =
                                   {
                                       number("frequency_hz", "hz", 1.2, open_closed(0, 100),
                                              "Frequency.",
                                              [](Scenario& s, double v) {
                                                s.ground_motion.frequency = v;
                                              }),
                                       number("amplitude_gal", "gal", 600,
                                              closed(0, kMaxAccelerationGal),
                                              "Peak acceleration A (the seed uses 400, 500 and 600 "
                                              "gal).",
                                              [](Scenario& s, double v) {
                                                s.ground_motion.amplitude = v;
                                              }),
                                       number("duration_s", "s", 20, open_closed(0, kMaxDuration),
                                              "Duration of the shaking.",
                                              [](Scenario& s, double v) {
                                                s.ground_motion.duration = v;
                                              }),
                                       number(
                                           "ramp_s", "s", 2, closed(0, kMaxDuration),
                                           "Length of the linear ramps in and out; at most half "
                                           "the "
                                           "duration.",
                                           [](Scenario& s, double v) { s.ground_motion.ramp = v; }),
                                       motion_at_field(),
                                   }},
                    .select = [](Scenario& s) { s.ground_motion.type = GroundMotion::Type::sine; }},
                   {.name = "record",
                    .object =
                        {.doc = "A recorded acceleration series, linearly interpolated in time.",
                         .fields = {required(number("time_step_s", "s", nullptr, open_closed(0, 1),
                                                    "Time between two values.")),
                                    acceleration_list("gal", "gal (cm/s^2)"),
                                    acceleration_list("g", "units of standard gravity"),
                                    acceleration_list("m_s2", "m/s^2"),
                                    number("scale_to_pga_gal", "gal", nullptr,
                                           open_closed(0, kMaxAccelerationGal),
                                           "Scale the record so that its peak |a| is this value; "
                                           "omitted: used as given."),
                                    motion_at_field()},
                         .exactly_one_of = {{"acceleration_gal", "acceleration_g",
                                             "acceleration_m_s2"}},
                         .finish = bind_record},
                    .select =
                        [](Scenario& s) { s.ground_motion.type = GroundMotion::Type::record; }},
                   {.name = "none",
                    .object = {.doc = "No shaking: the base stays at rest after gravity loading.",
                               .fields = {number("duration_s", "s", 0, closed(0, kMaxDuration),
                                                 "Simulated time after gravity loading.",
                                                 [](Scenario& s, double v) {
                                                   s.ground_motion.duration = v;
                                                 })}},
                    .select = [](Scenario& s) { s.ground_motion.type = GroundMotion::Type::none; }},
               }};
  return spec;
}

namespace {

const VariantSpec& rayleigh_spec() {
  static const VariantSpec spec{
      .discriminator = "",
      .forms = {
          {.name = "ratio",
           .object = {.doc = "The same damping ratio at two frequencies (validation.md section 4).",
                      .fields = {number("ratio", "", 0.05, half_open(0, 1),
                                        "Damping ratio xi at both frequencies."),
                                 Field{.key = "frequencies_hz",
                                       .kind = Kind::number_list,
                                       .unit = "hz",
                                       .default_value = {1.0, 10.0},
                                       .range = above(0),
                                       .size = {2, 2},
                                       .doc = "The two frequencies [f1, f2], f1 < f2."}},
                      .finish = bind_rayleigh_ratio}},
          {.name = "coefficients",
           .object =
               {.doc = "The coefficients of C = alpha M + beta K directly.",
                .fields = {required(number("alpha_per_s", "per_s", nullptr, at_least(0),
                                           "Mass-proportional coefficient alpha_R.",
                                           [](Scenario& s, double v) { s.damping.alpha = v; })),
                           required(number("beta_s", "s", nullptr, at_least(0),
                                           "Stiffness-proportional coefficient beta_R.",
                                           [](Scenario& s, double v) { s.damping.beta = v; }))}}},
      }};
  return spec;
}

}  // namespace

const ObjectSpec& damping_spec() {
  static const ObjectSpec spec{
      .doc = "Rayleigh damping for SPH (seed eqs. 8-11), active during shaking only.",
      .fields = {variant("rayleigh", rayleigh_spec(), {{"alpha_per_s", 0.0}, {"beta_s", 0.0}},
                         "Either {ratio, frequencies_hz} or {alpha_per_s, beta_s}; omitted: no "
                         "Rayleigh damping.")}};
  return spec;
}

const ObjectSpec& artificial_viscosity_spec() {
  static const ObjectSpec spec{
      .doc = "Pi_ij of seed eq. 12: alpha multiplies the linear term, beta the quadratic one.",
      .fields = {
          number("alpha", "", 0.01, closed(0, 10), "Linear coefficient alpha_Pi.",
                 [](Scenario& s, double v) { s.artificial_viscosity.alpha = v; }),
          number("beta", "", 0.001, closed(0, 10), "Quadratic coefficient beta_Pi.",
                 [](Scenario& s, double v) { s.artificial_viscosity.beta = v; }),
          number("eta", "", 0.1, open_closed(0, 1),
                 "phi = eta h in seed eq. 13, keeps the denominator positive.",
                 [](Scenario& s, double v) { s.artificial_viscosity.eta = v; }),
      }};
  return spec;
}

const ObjectSpec& artificial_stress_spec() {
  static const ObjectSpec spec{
      .doc =
          "Monaghan (2000) repulsive term where the stress is tensile. Off by default: it is "
          "a pair force that no energy defines, so it does work of its own (reported as "
          "/energy/artificial_stress_work); on an undamped elastic slope it drove a growing "
          "mode. Tension is bounded by material.tensile_strength_pa instead.",
      .fields = {
          boolean("enabled", false, "Apply the artificial stress.",
                  [](Scenario& s, bool v) { s.artificial_stress.enabled = v; }),
          number("coefficient", "", 0.3, closed(0, 1), "epsilon.",
                 [](Scenario& s, double v) { s.artificial_stress.coefficient = v; }),
          number("exponent", "", 4.0, closed(1, 10), "n in f_ij^n.",
                 [](Scenario& s, double v) { s.artificial_stress.exponent = v; }),
      }};
  return spec;
}

const ObjectSpec& time_integration_spec() {
  static const ObjectSpec spec{
      .doc =
          "Explicit step dt = cfl h / (Vp + |v|max), limited further by stiffness-proportional "
          "damping.",
      .fields = {number("cfl", "", 0.2, open_closed(0, 1), "Courant number.",
                        [](Scenario& s, double v) { s.time_integration.cfl = v; })}};
  return spec;
}

namespace {

const ObjectSpec& monitor_spec() {
  static const ObjectSpec spec{
      .doc =
          "A point whose nearest soil particle is sampled every sample_interval_s: given by its "
          "coordinates (x_m, y_m) or by a landmark of the geometry (plus offset_m), so that one "
          "monitor list serves slopes of any size.",
      .fields =
          {
              required(text("name", nullptr, {1, 64}, "^[A-Za-z0-9_-][A-Za-z0-9_.-]*$",
                            "Unique name, also the HDF5 group /monitors/<name>.")),
              number("x_m", "m", nullptr, {}, "x of the point."),
              number("y_m", "m", nullptr, {},
                     "y of the point; inside the soil or within "
                     "one particle spacing of its outline."),
              Field{.key = "landmark",
                    .kind = Kind::string,
                    .choices = landmark_names(),
                    .doc =
                        "A named point of the geometry instead of x_m, y_m: crest (the middle of "
                        "a slope's crest platform), crest_edge (the top of its face), toe (its "
                        "foot), mid_face, foundation_below_toe (half way down the foundation "
                        "under the toe). A polygon has crest and crest_edge only: its highest "
                        "vertex."},
              Field{.key = "offset_m",
                    .kind = Kind::number_list,
                    .unit = "m",
                    .size = {2, 2},
                    .doc = "[dx, dy] added to the landmark (or to x_m, y_m); absent: none."},
          },
      .exactly_one_of = {{"x_m", "landmark"}, {"y_m", "landmark"}}};
  return spec;
}

// A landmark is placed after binding, once the geometry is known (place_landmark_monitors):
// until then a landmark monitor's position is its offset alone.
void bind_monitors(Scenario& s, const json& si) {
  s.output.monitors.clear();
  for (const json& m : si) {
    const json offset = m.value("offset_m", json::array({0.0, 0.0}));
    const Vec2 given(m.value("x_m", 0.0), m.value("y_m", 0.0));
    s.output.monitors.push_back({m.at("name").get<std::string>(),
                                 given + Vec2(offset[0].get<double>(), offset[1].get<double>())});
  }
}

}  // namespace

const ObjectSpec& output_spec() {
  static const ObjectSpec spec{
      .doc = "Frames of every particle, and time series of monitors, energies and input motion.",
      .fields = {
          number("frame_interval_s", "s", 0.5, open_closed(0, kMaxDuration),
                 "Simulated time between two frames of every particle.",
                 [](Scenario& s, double v) { s.output.frame_interval = v; }),
          number("sample_interval_s", "s", 0.01, open_closed(0, kMaxDuration),
                 "Simulated time between two samples of the time series.",
                 [](Scenario& s, double v) { s.output.sample_interval = v; }),
          number("displacement_threshold_m", "m", 0.1, open_closed(0, kMaxDuration),
                 "A particle whose |u| exceeds it counts as displaced in the summary.",
                 [](Scenario& s, double v) { s.output.displacement_threshold = v; }),
          Field{.key = "monitors",
                .kind = Kind::object_list,
                .size = {0, 64},
                .doc = "Points to sample; omitted: one named \"crest\" at the crest edge (the "
                       "highest vertex of a polygon).",
                .object = &monitor_spec(),
                .sink = bind_monitors},
      }};
  return spec;
}

const ObjectSpec& strength_reduction_spec() {
  static const ObjectSpec spec{
      .doc =
          "Strength reduction (solver/strength_reduction.h): each trial divides c and tan(phi), "
          "peak and residual, and the tensile strength by a factor F, loads the slope by "
          "gravity (gravity_loading) and holds full gravity for hold_s; it fails when the crest "
          "moves more than failure_displacement_m during the hold, or diverges. The factor of "
          "safety is bisected between a standing and a failing F.",
      .fields = {
          number("lowest_factor", "", 0.5, open_closed(0, 100),
                 "F of the first trial, which should stand; below highest_factor.",
                 [](Scenario& s, double v) { s.strength_reduction.lowest_factor = v; }),
          number("highest_factor", "", 3.0, open_closed(0, 100),
                 "F of the second trial, which should fail.",
                 [](Scenario& s, double v) { s.strength_reduction.highest_factor = v; }),
          number("factor_tolerance", "", 0.02, closed(1e-4, 1),
                 "The bisection stops when the failing and the standing F are at most this "
                 "apart; the factor of safety is their midpoint. At least 1e-4: the failure "
                 "criterion itself moves F by more (docs/validation.md), and the bisection "
                 "needs a tolerance a double can halve down to.",
                 [](Scenario& s, double v) { s.strength_reduction.factor_tolerance = v; }),
          number("hold_s", "s", 1.0, open_closed(0, 1000),
                 "Time at full gravity after the gravity ramp, over which the crest's "
                 "displacement is measured.",
                 [](Scenario& s, double v) { s.strength_reduction.hold = v; }),
          number("failure_displacement_m", "m", 0.01, open_closed(0, 1000),
                 "A trial whose crest moves more than this during the hold has failed (the "
                 "default over the default hold: a crest still moving at 1 cm/s).",
                 [](Scenario& s, double v) { s.strength_reduction.failure_displacement = v; }),
      }};
  return spec;
}

}  // namespace slopesph::api
