#include "api/scenario_checks.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <set>
#include <string>

#include "api/material_checks.h"
#include "api/scenario_json.h"
#include "api/side_checks.h"
#include "api/water_table_checks.h"
#include "solver/compliant_base.h"
#include "solver/damping.h"
#include "solver/geometry.h"
#include "solver/ground_motion.h"

namespace slopesph::api {

namespace {

using nlohmann::json;

// An estimate enumerates lattice cells times polygon edges: bound the work of `validate`.
constexpr double kMaxLatticeWork = 1.0e9;


bool has_error_under(const std::vector<FieldError>& errors, const std::string& prefix) {
  const auto within = [](const std::string& pointer, const std::string& ancestor) {
    return pointer == ancestor || pointer.rfind(ancestor + "/", 0) == 0;
  };
  // An error at the field, inside it, or at an object that holds it ("" holds everything).
  return std::any_of(errors.begin(), errors.end(), [&](const FieldError& e) {
    return within(e.pointer, prefix) || within(prefix, e.pointer) || e.pointer.empty();
  });
}

double distance_to_segment(const Vec2& q, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0.0 ? std::clamp((q - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (q - (a + t * ab)).norm();
}

double distance_to_outline(const Vec2& q, const Polygon& polygon) {
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < polygon.size(); ++i)
    nearest =
        std::min(nearest, distance_to_segment(q, polygon[i], polygon[(i + 1) % polygon.size()]));
  return nearest;
}

struct Rule {
  std::vector<std::string> reads;  // pointers whose errors make the rule moot
  std::function<void(const Scenario&, const json&, std::vector<FieldError>&)> check;
};

void check_outline(const Scenario& s, const json&, std::vector<FieldError>& errors) {
  if (is_simple_polygon(soil_polygon(s.geometry))) return;
  if (s.geometry.type == Geometry::Type::polygon)
    errors.push_back({"/geometry/vertices_m",
                      "is not a simple polygon: two edges cross or touch, or the area is zero"});
  else
    errors.push_back({"/geometry", "the slope's outline is not a simple polygon"});
}

// `material` alone: the document's only soil (check_material_list covers `materials`).
void check_single_strength_drop(const Scenario& s, const json& walked,
                                std::vector<FieldError>& errors) {
  if (!walked.contains("materials")) check_strength_drop(s.materials.front(), "/material", errors);
}

void check_single_dilation(const Scenario& s, const json& walked, std::vector<FieldError>& errors) {
  if (!walked.contains("materials")) check_dilation(s.materials.front(), "/material", errors);
}

void check_support(const Scenario& s, const json&, std::vector<FieldError>& errors) {
  const Discretization& d = s.discretization;
  const double needed = 2.0 * d.smoothing_length_ratio;  // kernel support 2h, in spacings
  if (static_cast<double>(d.boundary_layers) + 1e-9 < needed)
    errors.push_back({"/discretization/boundary_layers",
                      "must be at least " + format_number(std::ceil(needed - 1e-9)) +
                          ": the rigid base must be as thick as the kernel support 2h = " +
                          format_number(needed) + " particle spacings"});
}

void check_ground_motion(const Scenario& s, const json& walked, std::vector<FieldError>& errors) {
  const GroundMotion& g = s.ground_motion;
  if (g.type == GroundMotion::Type::sine && 2.0 * g.ramp > g.duration)
    errors.push_back({"/ground_motion/ramp_s", "must be at most half of duration_s (" +
                                                   format_number(g.duration) + " s), got " +
                                                   format_number(g.ramp)});
  if (g.type == GroundMotion::Type::record &&
      walked.at("ground_motion").contains("scale_to_pga_gal") &&
      std::all_of(g.acceleration.begin(), g.acceleration.end(), [](double a) { return a == 0; }))
    errors.push_back(
        {"/ground_motion/scale_to_pga_gal", "cannot scale a record whose values are all zero"});
}

// A compliant base takes the incident wave from an outcrop motion (solver/compliant_base.h).
void check_compliant_base(const Scenario& s, const json&, std::vector<FieldError>& errors) {
  if (s.base.type != BaseBoundary::Type::compliant) return;
  if (s.ground_motion.type != GroundMotion::Type::none &&
      s.ground_motion.motion_at == GroundMotion::RecordedAt::within)
    errors.push_back({"/ground_motion/motion_at",
                      "a compliant base needs an outcrop motion: a within motion (the total "
                      "motion at the base's depth) would need deconvolution through the model; "
                      "give an outcrop motion or use base type \"rigid\""});
  // Any material may reach the base, dry or (under a water table) saturated: each is checked.
  for (const Material& dry : s.materials) {
    Material saturated = dry;
    saturated.density = saturated_density(dry);
    const bool wet = !s.water_table.vertices.empty();
    if (stable_under(s.base, dry) && (!wet || stable_under(s.base, saturated))) continue;
    errors.push_back({"/base", "the half-space of a compliant base must not be softer than any "
                               "soil that may stand on it: its impedances rho c_s and rho c_p "
                               "must be at least those of material \"" + dry.name + "\"" +
                               (wet ? " (dry and saturated)" : "") +
                               " (the dashpot balance is explicit and unstable under a softer "
                               "half-space)"});
    return;
  }
}

void check_rayleigh(const Scenario&, const json& walked, std::vector<FieldError>& errors) {
  const json& rayleigh = walked.at("damping").at("rayleigh");
  if (!rayleigh.contains("frequencies_hz")) return;
  const json& f = rayleigh.at("frequencies_hz");
  if (f.size() == 2 && !(f[0].get<double>() < f[1].get<double>()))
    errors.push_back({"/damping/rayleigh/frequencies_hz",
                      "must be two increasing frequencies f1 < f2, got " + f.dump()});
}

void check_monitors(const Scenario& s, const json&, std::vector<FieldError>& errors) {
  const Polygon outline = soil_polygon(s.geometry);
  const double tolerance = s.discretization.particle_spacing;
  std::set<std::string> names;
  for (std::size_t i = 0; i < s.output.monitors.size(); ++i) {
    const Monitor& m = s.output.monitors[i];
    const std::string pointer = "/output/monitors/" + std::to_string(i);
    if (!names.insert(m.name).second)
      errors.push_back({pointer + "/name", "repeats the monitor name \"" + m.name + "\""});
    if (std::isnan(m.position.x())) continue;  // a landmark the geometry lacks: reported
    const bool near = point_in_polygon(m.position, outline) ||
                      distance_to_outline(m.position, outline) <= tolerance;
    if (!near)
      errors.push_back({pointer, "lies outside the soil: (" + format_number(m.position.x()) + ", " +
                                     format_number(m.position.y()) +
                                     ") m is more than one particle spacing from the outline"});
  }
}

// A search range that holds a bisection, and no boundary that acts only while shaking (a
// strength-reduction run loads by gravity and holds: it would be silently ignored).
void check_strength_reduction(const Scenario& s, const json&, std::vector<FieldError>& errors) {
  const StrengthReduction& r = s.strength_reduction;
  if (!(r.lowest_factor < r.highest_factor))
    errors.push_back({"/strength_reduction/highest_factor",
                      "must be above lowest_factor (" + format_number(r.lowest_factor) + "), got " +
                          format_number(r.highest_factor)});
  else if (!(r.factor_tolerance < r.highest_factor - r.lowest_factor))
    errors.push_back({"/strength_reduction/factor_tolerance",
                      "must be below highest_factor - lowest_factor (" +
                          format_number(r.highest_factor - r.lowest_factor) + "), got " +
                          format_number(r.factor_tolerance) + ": no trial would lie between them"});
  if (s.analysis != Analysis::strength_reduction) return;
  const std::string no_shaking = ", and a strength-reduction run has no shaking";
  if (s.base.type == BaseBoundary::Type::compliant)
    errors.push_back({"/base/type", "a compliant base acts only while shaking" + no_shaking +
                                        ": give \"rigid\" or leave `base` out"});
  if (s.discretization.side_boundary == SideBoundary::free_field)
    errors.push_back({"/discretization/side_boundary",
                      "free-field sides act only while shaking (rollers before)" + no_shaking +
                          ": give \"roller\""});
}

const std::vector<Rule>& rules() {
  static const std::vector<Rule> all = {
      {{"/geometry"}, check_outline},
      {{"/material/cohesion_peak_pa", "/material/cohesion_residual_pa",
        "/material/friction_angle_peak_deg", "/material/friction_angle_residual_deg"},
       check_single_strength_drop},
      {{"/material/friction_angle_peak_deg", "/material/friction_angle_residual_deg",
        "/material/dilation_angle_deg"},
       check_single_dilation},
      {{"/materials", "/material_zones"}, check_material_list},
      {{"/water_table", "/geometry", "/material", "/materials"}, check_water_table},
      {{"/discretization"}, check_support},
      {{"/geometry", "/discretization"}, check_side_boundary},
      {{"/ground_motion"}, check_ground_motion},
      {{"/damping"}, check_rayleigh},
      {{"/base", "/ground_motion"}, check_compliant_base},
      {{"/output/monitors", "/geometry", "/discretization/particle_spacing_m"}, check_monitors},
      {{"/strength_reduction"}, check_strength_reduction},
  };
  return all;
}

}  // namespace

void check_consistency(const Scenario& scenario, const json& walked,
                       std::vector<FieldError>& errors) {
  const std::vector<FieldError> field_errors = errors;
  for (const Rule& rule : rules()) {
    const bool moot = std::any_of(rule.reads.begin(), rule.reads.end(), [&](const std::string& p) {
      return has_error_under(field_errors, p);
    });
    if (!moot) rule.check(scenario, walked, errors);
  }
}

namespace {

// A count for a message: "about 12640" while the digits mean something, "about 1.2e+20" above.
std::string about(double count) {
  if (!std::isfinite(count)) return "more than 1e+308";
  if (count < 1.0e15) return "about " + std::to_string(std::llround(count));
  return "about " + format_number(count);
}

void particles_over_budget(double particles, const std::string& detail, const Limits& limits,
                           std::vector<FieldError>& errors) {
  errors.push_back({"/discretization/particle_spacing_m",
                    "the model needs " + about(particles) + " particles" + detail +
                        ", above the limit of " + std::to_string(limits.max_particles) +
                        "; use a larger spacing or a smaller model"});
}

void steps_over_budget(double steps, const std::string& detail, const Limits& limits,
                       std::vector<FieldError>& errors) {
  errors.push_back({"", "the run needs " + about(steps) + " time steps" + detail +
                            ", above the limit of " + std::to_string(limits.max_steps) +
                            "; shorten the durations or use a larger spacing"});
}

// Counts in floating point, which cannot overflow: a model far over a budget (or too large to
// count at all) is refused from these before estimate() rounds anything to an integer.
struct RoughCost {
  double soil_particles = 0.0;
  double particles = 0.0;
  double steps = 0.0;
  double lattice_work = 0.0;  // cells of the bounding box times edges, the cost of counting
};

RoughCost rough_cost(const Scenario& s) {
  const Polygon outline = soil_polygon(s.geometry);
  const double dp = s.discretization.particle_spacing;
  const BoundingBox box = bounding_box(outline);
  const double width = (box.max.x() - box.min.x()) / dp;
  const double height = (box.max.y() - box.min.y()) / dp;
  RoughCost cost;
  cost.soil_particles = std::abs(signed_area(outline)) / (dp * dp);
  cost.particles =
      cost.soil_particles + width * static_cast<double>(s.discretization.boundary_layers);
  cost.lattice_work = width * height * static_cast<double>(outline.size());
  cost.steps = s.gravity_loading.duration / stable_time_step(s, 0.0, false) +
               shaking_duration(s.ground_motion) / stable_time_step(s, 0.0, true);
  return cost;
}

// Too large to count in integers (estimate() rounds to long) and over the limit beyond doubt:
// the lattice count is within a few percent of the area's.
bool uncountable(double rough, long limit) {
  return !std::isfinite(rough) || rough > std::max(1.0e15, 2.0 * static_cast<double>(limit));
}

}  // namespace

Estimate check_budgets(const Scenario& s, const Limits& limits, std::vector<FieldError>& errors) {
  const RoughCost rough = rough_cost(s);
  const bool too_many_particles = uncountable(rough.particles, limits.max_particles);
  const bool too_many_steps = uncountable(rough.steps, limits.max_steps);
  if (too_many_particles || too_many_steps) {
    // No exact estimate: the rough counts stand for it in both messages.
    if (rough.particles > static_cast<double>(limits.max_particles) || too_many_particles)
      particles_over_budget(rough.particles, "", limits, errors);
    if (rough.steps > static_cast<double>(limits.max_steps) || too_many_steps)
      steps_over_budget(rough.steps, "", limits, errors);
    return {};
  }
  // estimate() counts lattice cells below 4e6 soil particles (solver/estimate.cc), by area above.
  if (rough.soil_particles <= 4.0e6 && rough.lattice_work > kMaxLatticeWork) {
    errors.push_back({"/discretization/particle_spacing_m",
                      "the model is too large to estimate: counting its particles means " +
                          format_number(rough.lattice_work) + " lattice tests at this spacing"});
    return {};
  }
  const Estimate e = estimate(s);
  if (e.soil_particles == 0)  // a run of it would report a displacement of 0 m, of nothing
    errors.push_back({"/discretization/particle_spacing_m",
                      "places no soil particle: no lattice point at dp = " +
                          format_number(s.discretization.particle_spacing) +
                          " m lies inside the outline (" +
                          format_number(std::abs(signed_area(soil_polygon(s.geometry)))) +
                          " m^2 of soil); use a smaller spacing"});
  const long particles = e.soil_particles + e.boundary_particles;
  if (particles > limits.max_particles)
    particles_over_budget(static_cast<double>(particles),
                          " (" + std::to_string(e.soil_particles) + " soil + " +
                              std::to_string(e.boundary_particles) + " boundary)",
                          limits, errors);
  const long steps = e.gravity_steps + e.shaking_steps;
  if (steps > limits.max_steps)
    steps_over_budget(static_cast<double>(steps),
                      " (" + std::to_string(e.gravity_steps) + " gravity loading + " +
                          std::to_string(e.shaking_steps) +
                          " shaking at dt = " + format_number(e.time_step) + " s)",
                      limits, errors);
  return e;
}

Monitor default_crest_monitor(const Geometry& geometry) {
  const Vec2 crest = landmarks(geometry).crest;
  // Micrometres: keeps 70.00000000000001 (from tan(45 deg)) out of the normalized document.
  const auto round = [](double v) { return std::round(v * 1.0e6) / 1.0e6; };
  return {"crest", Vec2(round(crest.x()), round(crest.y()))};
}

}  // namespace slopesph::api
