#include "server/results/summary_fields.h"

#include <cmath>
#include <type_traits>

#include <nlohmann/json.hpp>

#include "server/results/result_metadata.h"
#include "server/results/run_job.h"
#include "solver/scenario.h"

namespace slopesph::results {

namespace {

// The double nearest to a whole number of `resolution`s (1e-3: printed with at most 3 decimals).
double round_to(double value, double resolution) {
  const double per_unit = std::round(1.0 / resolution);
  return std::round(value * per_unit) / per_unit;
}

// `value` with `digits` significant digits (NaN and infinities as they are).
double round_significant(double value, int digits) {
  if (!std::isfinite(value) || value == 0.0) return value;
  const int exponent = static_cast<int>(std::floor(std::log10(std::fabs(value))));
  const double scale = std::pow(10.0, digits - 1 - exponent);
  return std::round(value * scale) / scale;
}

nlohmann::ordered_json rounded(const std::variant<double, std::int64_t, bool>& value) {
  return std::visit(
      [](const auto& v) -> nlohmann::ordered_json {
        if constexpr (std::is_same_v<std::decay_t<decltype(v)>, double>) {
          return round_significant(v, kSummarySignificantDigits);
        } else {
          return v;
        }
      },
      value);
}

}  // namespace

SummaryIdentity summary_identity(const std::string& job_id, const std::string& scenario_json) {
  SummaryIdentity identity{job_id, "", {}, std::nullopt};
  const nlohmann::json scenario = nlohmann::json::parse(scenario_json, nullptr, false);
  if (!scenario.is_object()) return identity;
  if (const auto name = scenario.find("name"); name != scenario.end() && name->is_string()) {
    identity.scenario_name = name->get<std::string>();
  }
  if (const auto tags = scenario.find("tags"); tags != scenario.end() && tags->is_object()) {
    for (const auto& [key, value] : tags->items()) {
      if (value.is_string()) identity.tags[key] = value.get<std::string>();
    }
  }
  return identity;
}

namespace {

// analysis "strength_reduction" only, so that a dynamic run's table is what it was.
std::vector<SummaryField> strength_reduction_fields(const StrengthReductionAnswer& a) {
  using I = std::int64_t;
  return {
      {kStrengthReductionFactorName, a.factor_of_safety,
       "factor of safety by SPH strength reduction: the midpoint of the last bracket of a "
       "standing and a failing trial (NaN when the range did not bracket it)"},
      {"strength_reduction_stable_factor", a.stable_factor,
       "the largest trial factor that stood (NaN when none did)"},
      {"strength_reduction_failed_factor", a.failed_factor,
       "the smallest trial factor that failed (NaN when none did); the figures of this summary "
       "are its trial's, displacements since loading began"},
      {"strength_reduction_bracketed", a.bracketed,
       "lowest_factor stood and highest_factor failed, so the bisection ran"},
      {"strength_reduction_trial_count", static_cast<I>(a.trials.size()),
       "trials run (strength_reduction_trials lists them)"},
  };
}

std::vector<SummaryField> dynamic_fields(const Summary& s) {
  using I = std::int64_t;
  return {
      {"crest_displacement_x_m", s.crest_displacement_x,
       "permanent horizontal displacement of the crest point (crest_point_x_m, crest_point_y_m)"},
      {"crest_displacement_y_m", s.crest_displacement_y,
       "permanent vertical displacement of the crest point (settlement negative)"},
      {"crest_displacement_m", s.crest_displacement, "magnitude of the crest displacement"},
      {"crest_point_x_m", s.crest_point.x(),
       "where the crest figures are read: the initial x of the soil particle that started "
       "nearest the crest edge (the crest_edge landmark: a slope's top of face, a polygon's "
       "highest vertex), not the scenario's crest monitor"},
      {"crest_point_y_m", s.crest_point.y(), "and its initial y"},
      {"limit_equilibrium_factor_of_safety", s.limit_equilibrium.factor_of_safety,
       "static factor of safety of the critical circle, Bishop's simplified method at peak "
       "strength (stability/; NaN when no circle was admissible)"},
      {"yield_coefficient_kh", s.limit_equilibrium.yield_coefficient,
       "k_y: the horizontal seismic coefficient at which the limit-equilibrium factor of safety "
       "is 1 (negative: the slope fails under gravity)"},
      {"critical_circle_centre_x_m", s.limit_equilibrium.circle_centre.x(),
       "the static critical circle's centre: x"},
      {"critical_circle_centre_y_m", s.limit_equilibrium.circle_centre.y(), "and y"},
      {"critical_circle_radius_m", s.limit_equilibrium.circle_radius, "and its radius"},
      {"spencer_factor_of_safety", s.limit_equilibrium.spencer_factor_of_safety,
       "static factor of safety of Spencer's critical circle at peak strength (stability/; NaN, "
       "with the warning spencer_not_converged, where his method has no solution)"},
      {"spencer_interslice_force_angle_deg",
       s.limit_equilibrium.spencer_interslice_angle * 180.0 / kPi,
       "Spencer's interslice force angle theta on that circle"},
      {"spencer_yield_coefficient_kh", s.limit_equilibrium.spencer_yield_coefficient,
       "k_y by Spencer's method: the kh at which his factor of safety is 1"},
      {"newmark_displacement_m", s.limit_equilibrium.newmark_displacement,
       "Newmark (1965) rigid-block permanent displacement at k_y under the input motion, "
       "downslope: the closed-form estimate beside crest_displacement_m (NaN when k_y <= 0)"},
      {"max_displacement_m", s.max_displacement, "largest |u| of any soil particle"},
      {"displaced_area_m2", s.displaced_area,
       "area of soil whose |u| exceeds displacement_threshold_m"},
      {"displacement_threshold_m", s.displacement_threshold, "threshold of displaced_area_m2"},
      {"runout_distance_m", s.runout_distance,
       "how far displaced soil travelled past the toe, toward the face"},
      {"slip_surface_formed", s.slip_surface_formed,
       "a connected band of plastic shear crosses the slope"},
      {"slip_surface_left_exit_x_m", s.slip_surface_exits[0].x(),
       "where the slip surface comes out, its exit of lower x (a slope's toe side): x; NaN "
       "when none formed"},
      {"slip_surface_left_exit_y_m", s.slip_surface_exits[0].y(), "and y"},
      {"slip_surface_right_exit_x_m", s.slip_surface_exits[1].x(),
       "its exit of higher x (behind a slope's crest): x"},
      {"slip_surface_right_exit_y_m", s.slip_surface_exits[1].y(), "and y"},
      {"slip_surface_wall_clearance_m", s.slip_surface_wall_clearance,
       "smallest distance from the slip surface to a side wall (slip_surface_at_wall warns "
       "below 2 particle spacings); NaN when none formed"},
      {"max_plastic_strain", s.max_plastic_strain, "largest accumulated plastic shear strain"},
      {"sheared_particles_1pct", I{s.sheared_1pct.particles},
       "soil particles whose accumulated plastic shear strain exceeds 1 %"},
      {"sheared_area_1pct_m2", s.sheared_1pct.area, "their area"},
      {"sheared_particles_10pct", I{s.sheared_10pct.particles},
       "soil particles whose accumulated plastic shear strain exceeds 10 %"},
      {"sheared_area_10pct_m2", s.sheared_10pct.area, "their area"},
      {"failed_particles", I{s.failed_particles},
       "particles that reached peak strength at least once (on residual strength since)"},
      {"free_field_left_failure_bottom_m", s.free_field_failure[0].bottom,
       "the lowest height at which the left free-field column (the level ground beside the "
       "model: coupled with free-field sides, watched beside rollers) reached its strength; NaN "
       "where it stayed elastic (warning free_field_failed)"},
      {"free_field_left_failure_top_m", s.free_field_failure[0].top, "and the highest"},
      {"free_field_right_failure_bottom_m", s.free_field_failure[1].bottom,
       "the same for the right free-field column"},
      {"free_field_right_failure_top_m", s.free_field_failure[1].top, "and the highest"},
      {"gravity_kinetic_energy_ratio", s.gravity.kinetic_energy_ratio,
       "kinetic energy / work of gravity at the end of gravity loading"},
      {"gravity_kinetic_energy_j_per_m", s.gravity.kinetic_energy,
       "kinetic energy of the soil at the end of gravity loading"},
      {"gravity_max_velocity_m_s", s.gravity.max_velocity,
       "largest particle speed at the end of gravity loading"},
      {"gravity_steps", I{s.gravity.steps}, "time steps of gravity loading"},
      {"gravity_yielded_particles", I{s.gravity.yielded_particles},
       "soil particles that reached their peak strength during gravity loading, on residual "
       "strength since (the plastic zone of the initial state; in failed_particles too)"},
      {"steps", I{s.steps}, "time steps, gravity loading and shaking"},
      {"simulated_time_s", s.simulated_time, "shaking time simulated"},
      {"csph_fallbacks", I{s.csph_fallbacks},
       "particle-steps whose CSPH matrix was near-singular (plain SPH gradient used)"},
      {"highest_frequency_rad_s", s.highest_frequency,
       "highest frequency of the elastic operator, last measured; sets the damped step limit "
       "(0: not measured, without stiffness damping)"},
      {"energy_work_in_j_per_m", s.energy.work_in,
       "work done on the soil during shaking: gravity, base motion, artificial stress, boundary, "
       "base dashpots"},
      {"energy_artificial_stress_work_j_per_m", s.energy.artificial_stress_work,
       "the artificial stress's part of the work in (a numerical device, 0 when it is off)"},
      {"energy_base_dashpot_work_j_per_m", s.energy.base_dashpot_work,
       "a compliant base's part of the work in: minus the energy radiated into the half-space "
       "(0 on a rigid base)"},
      {"energy_stored_j_per_m", s.energy.stored,
       "change of the soil's kinetic + elastic strain energy during shaking"},
      {"energy_dissipated_j_per_m", s.energy.dissipated,
       "dissipated during shaking by Rayleigh damping, artificial viscosity and plastic flow"},
      {"energy_balance_error", s.energy.balance_error,
       "largest |work in - (stored + dissipated)| over the shaking / largest max(|work in|, "
       "|stored| + dissipated): how far the energy account fails to close"},
      {"gravity_loading_damping_j_per_m", s.energy.loading_damping,
       "dissipated by the velocity damping of gravity loading (seed eq. 19), before shaking"},
  };
}

}  // namespace

std::vector<SummaryField> summary_fields(const Summary& s) {
  std::vector<SummaryField> fields = dynamic_fields(s);
  if (s.strength_reduction.present) {
    for (SummaryField& field : strength_reduction_fields(s.strength_reduction))
      fields.push_back(std::move(field));
  }
  return fields;
}

std::vector<std::string> summary_field_names(bool strength_reduction) {
  Summary summary;
  summary.strength_reduction.present = strength_reduction;
  std::vector<std::string> names;
  for (const SummaryField& field : summary_fields(summary)) names.push_back(field.name);
  return names;
}

namespace {

nlohmann::ordered_json strength_trials_json(const std::vector<StrengthTrial>& trials) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const StrengthTrial& t : trials) {
    list.push_back({{"factor", round_significant(t.factor, kSummarySignificantDigits)},
                    {"outcome", outcome_name(t.outcome)},
                    {"hold_displacement_m",
                     round_significant(t.hold_displacement, kSummarySignificantDigits)},
                    {"crest_displacement_m",
                     round_significant(t.crest_displacement, kSummarySignificantDigits)},
                    {"max_plastic_strain",
                     round_significant(t.max_plastic_strain, kSummarySignificantDigits)},
                    {"steps", t.steps}});
  }
  return list;
}

}  // namespace

std::string summary_to_json(const Summary& summary, const SummaryIdentity& identity) {
  nlohmann::ordered_json warnings = nlohmann::ordered_json::array();
  for (const Warning& warning : summary.warnings) {
    nlohmann::ordered_json& entry = warnings.emplace_back(nlohmann::ordered_json::object());
    for (const auto& [name, member] : kWarningMembers) entry[name] = warning.*member;
  }
  // First: a pipeline, or a person, reading the top of the file sees them before any number.
  nlohmann::ordered_json document = nlohmann::ordered_json::object();
  document[kWarningsName] = warnings;
  document["job_id"] =
      identity.job_id.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(identity.job_id);
  document["scenario_name"] = identity.scenario_name;
  document["tags"] = identity.tags;
  if (identity.sweep) {
    const SummarySweep& sweep = *identity.sweep;
    document["sweep"] = {
        {"sweep_id", sweep.sweep_id.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(sweep.sweep_id)},
        {"member", sweep.member},
        {"varied", nlohmann::ordered_json::parse(sweep.varied_json, nullptr, false)}};
  }
  document["code_version"] = code_version();
  document["format_version"] = kFormatVersion;
  for (const SummaryField& field : summary_fields(summary))
    document[field.name] = rounded(field.value);
  for (const SummaryPolyline& polyline : kSummaryPolylines) {
    nlohmann::ordered_json& points = document[polyline.json_name] = nlohmann::ordered_json::array();
    for (const Vec2& x : summary.*polyline.member)
      points.push_back(
          {round_to(x.x(), kPolylineResolution), round_to(x.y(), kPolylineResolution)});
  }
  if (summary.strength_reduction.present)
    document[kStrengthTrialsName] = strength_trials_json(summary.strength_reduction.trials);
  return document.dump(2) + "\n";
}

}  // namespace slopesph::results
