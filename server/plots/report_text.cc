#include "server/plots/report_text.h"

#include <cstdio>

namespace slopesph::plots {
namespace {

using nlohmann::json;

// object[key], or null when the object or the key is missing.
const json& field(const json& object, const char* key) {
  static const json none;
  if (!object.is_object()) return none;
  const auto found = object.find(key);
  return found == object.end() ? none : *found;
}

// A summary number as summary.json writes it (its 6 significant digits, JSON's shortest form);
// "n/a" for null (not a finite number), "?" for a key the summary does not have.
std::string figure(const json& summary, const char* key) {
  const json& value = field(summary, key);
  if (value.is_number()) return value.dump();
  if (value.is_boolean()) return value.get<bool>() ? "yes" : "no";
  return summary.is_object() && summary.contains(key) ? "n/a" : "?";
}

// A scenario number for the prose: %g (the document's own figures read as their author wrote
// them), times `scale` for a change of unit; "?" when missing.
std::string number(const json& value, double scale = 1.0) {
  if (!value.is_number()) return "?";
  char text[32];
  std::snprintf(text, sizeof text, "%g", value.get<double>() * scale);
  return text;
}

std::string text_of(const json& value) {
  return value.is_string() ? value.get<std::string>() : "?";
}

// What the soil stands on during shaking (gravity loading always stands on the rigid base).
std::string base_words(const json& scenario) {
  const json& base = field(scenario, "base");
  if (text_of(field(base, "type")) != "compliant") return "a rigid base";
  const json& modulus = field(base, "youngs_modulus_pa");
  return "a compliant base (an elastic half-space behind Lysmer-Kuhlemeyer dashpots, " +
         (modulus.is_number() ? "E " + number(modulus, 1e-6) + " MPa"
                              : std::string("the constants of the soil above it")) +
         ")";
}

std::string geometry_words(const json& scenario) {
  const json& geometry = field(scenario, "geometry");
  const std::string type = text_of(field(geometry, "type"));
  if (type == "slope") {
    return "slope face " + number(field(geometry, "height_m")) + " m high at " +
           number(field(geometry, "angle_deg")) + " deg, crest platform " +
           number(field(geometry, "crest_width_m")) + " m, toe platform " +
           number(field(geometry, "toe_width_m")) + " m, over " +
           number(field(geometry, "foundation_depth_m")) + " m of soil on " +
           base_words(scenario);
  }
  if (type == "polygon") {
    const json& vertices = field(geometry, "vertices_m");
    return "soil outline of " + std::to_string(vertices.is_array() ? vertices.size() : 0) +
           " vertices on " + base_words(scenario);
  }
  return type;
}

std::string groundwater_words(const json& scenario) {
  const json& table = field(scenario, "water_table");
  if (!table.is_object()) return "none (dry ground)";
  const json& vertices = field(table, "vertices_m");
  const bool seepage = text_of(field(table, "pore_pressure")) == "parallel_seepage";
  return "phreatic line of " + std::to_string(vertices.is_array() ? vertices.size() : 0) +
         " vertices, " +
         (seepage ? "pore pressure of seepage parallel to it" : "hydrostatic pore pressure") +
         " below it; drained: no pore-pressure generation under shaking";
}

std::string soil_words(const json& m) {
  const json& saturated = field(m, "saturated_density_kg_m3");
  const std::string below_water =
      saturated.is_number() ? " (" + number(saturated) + " saturated)" : std::string();
  return number(field(m, "density_kg_m3")) + " kg/m3" + below_water + ", E " +
         number(field(m, "youngs_modulus_pa"), 1e-6) + " MPa, nu " +
         number(field(m, "poisson_ratio")) + "; peak c " +
         number(field(m, "cohesion_peak_pa"), 1e-3) + " kPa, phi " +
         number(field(m, "friction_angle_peak_deg")) + " deg; residual c " +
         number(field(m, "cohesion_residual_pa"), 1e-3) + " kPa, phi " +
         number(field(m, "friction_angle_residual_deg")) + " deg";
}

// `materials` (layered ground) when the document has it, else its one `material`.
std::string soils_words(const json& scenario) {
  const json& list = field(scenario, "materials");
  if (!list.is_array()) return soil_words(field(scenario, "material"));
  std::string words;
  for (const json& m : list)
    words += (words.empty() ? "" : "; ") + text_of(field(m, "name")) + ": " + soil_words(m);
  const json& zones = field(scenario, "material_zones");
  return words + " (" + std::to_string(zones.is_array() ? zones.size() : 0) +
         " zones place them)";
}

std::string motion_words(const json& motion) {
  const std::string type = text_of(field(motion, "type"));
  if (type == "sine") {
    return "sine, " + number(field(motion, "amplitude_gal")) + " gal (" +
           number(field(motion, "amplitude_gal"), 0.01) + " m/s2) at " +
           number(field(motion, "frequency_hz")) + " Hz for " +
           number(field(motion, "duration_s")) + " s, ramps of " + number(field(motion, "ramp_s")) +
           " s";
  }
  if (type == "record") {
    std::size_t values = 0;
    for (const char* key : {"acceleration_gal", "acceleration_g", "acceleration_m_s2"})
      if (field(motion, key).is_array()) values = field(motion, key).size();
    const json& step = field(motion, "time_step_s");
    const double duration = step.is_number() ? step.get<double>() * double(values) : 0.0;
    std::string words = "record of " + std::to_string(values) + " values every " + number(step) +
                        " s (" + number(json(duration)) + " s)";
    if (field(motion, "scale_to_pga_gal").is_number())
      words += ", scaled to a peak of " + number(field(motion, "scale_to_pga_gal")) + " gal";
    return words;
  }
  if (type == "none") return "none (" + number(field(motion, "duration_s")) + " s at rest)";
  return type;
}

std::string damping_words(const json& scenario) {
  const json& rayleigh = field(field(scenario, "damping"), "rayleigh");
  std::string words;
  if (field(rayleigh, "ratio").is_number()) {
    const json& f = field(rayleigh, "frequencies_hz");
    words = "Rayleigh " + number(field(rayleigh, "ratio"), 100.0) + " % at " +
            (f.is_array() && f.size() == 2 ? number(f[0]) + " and " + number(f[1]) : "?") + " Hz";
  } else {
    words = "Rayleigh alpha " + number(field(rayleigh, "alpha_per_s")) + " 1/s, beta " +
            number(field(rayleigh, "beta_s")) + " s";
  }
  const json& viscosity = field(scenario, "artificial_viscosity");
  return words + "; artificial viscosity alpha " + number(field(viscosity, "alpha")) + ", beta " +
         number(field(viscosity, "beta"));
}

std::string particle_words(const json& d) {
  return "spacing " + number(field(d, "particle_spacing_m")) + " m, smoothing length " +
         number(field(d, "smoothing_length_ratio")) + " spacings, " +
         number(field(d, "boundary_layers")) + " base layers, " +
         text_of(field(d, "side_boundary")) + " side walls";
}

bool is_strength_reduction(const json& scenario) {
  return text_of(field(scenario, "analysis")) == "strength_reduction";
}

// A strength-reduction run's search, in place of the motion it does not apply.
std::string search_words(const json& search) {
  return "none: strength reduction, trial factors F from " +
         number(field(search, "lowest_factor")) + " to " +
         number(field(search, "highest_factor")) + " bisected to " +
         number(field(search, "factor_tolerance")) + ", each gravity loading then " +
         number(field(search, "hold_s")) +
         " s held; a trial fails when the crest moves more than " +
         number(field(search, "failure_displacement_m")) + " m in the hold";
}

std::vector<ReportRow> scenario_rows(const json& scenario) {
  const json& gravity = field(scenario, "gravity_loading");
  const ReportRow motion =
      is_strength_reduction(scenario)
          ? ReportRow{"base motion", search_words(field(scenario, "strength_reduction"))}
          : ReportRow{"base motion", motion_words(field(scenario, "ground_motion"))};
  return {
      {"geometry", geometry_words(scenario)},
      {"soil", soils_words(scenario)},
      {"groundwater", groundwater_words(scenario)},
      motion,
      {"damping", damping_words(scenario)},
      {"particles", particle_words(field(scenario, "discretization"))},
      {"gravity loading", number(field(gravity, "duration_s")) + " s, damping ratio " +
                              number(field(gravity, "damping_ratio"))},
  };
}

// "(a, b)". Appended, not "(" + a: GCC 12 warns falsely (-Wrestrict) on const char* + string&&.
std::string pair(const std::string& a, const std::string& b) {
  std::string text(1, '(');
  text.append(a).append(", ").append(b).append(")");
  return text;
}

std::vector<ReportRow> answer_rows(const json& s) {
  std::vector<ReportRow> rows;
  if (s.is_object() && s.contains("strength_reduction_factor_of_safety"))
    rows.push_back({"factor of safety (SPH strength reduction)",
                    figure(s, "strength_reduction_factor_of_safety") + " (stood " +
                        figure(s, "strength_reduction_stable_factor") + ", failed " +
                        figure(s, "strength_reduction_failed_factor") + ")"});
  const std::vector<ReportRow> every_run = {
      {"static factor of safety (Bishop, limit equilibrium)",
       figure(s, "limit_equilibrium_factor_of_safety")},
      {"critical circle: centre (x, y), radius",
       pair(figure(s, "critical_circle_centre_x_m"), figure(s, "critical_circle_centre_y_m")) +
           " m, R " + figure(s, "critical_circle_radius_m") + " m"},
      {"yield coefficient k_y (horizontal, FoS = 1)", figure(s, "yield_coefficient_kh")},
      {"static factor of safety (Spencer, his critical circle)",
       figure(s, "spencer_factor_of_safety") + ", interslice force angle " +
           figure(s, "spencer_interslice_force_angle_deg") + " deg"},
      {"yield coefficient k_y (Spencer)", figure(s, "spencer_yield_coefficient_kh")},
      {"Newmark rigid-block displacement at k_y", figure(s, "newmark_displacement_m") + " m"},
      {"SPH crest displacement |u|", figure(s, "crest_displacement_m") + " m"},
      {"SPH crest displacement (x, y)",
       pair(figure(s, "crest_displacement_x_m"), figure(s, "crest_displacement_y_m")) + " m"},
      {"SPH largest displacement", figure(s, "max_displacement_m") + " m"},
      {"SPH slip surface formed", figure(s, "slip_surface_formed")},
      {"SPH soil sheared over 10 %", figure(s, "sheared_area_10pct_m2") + " m2"},
  };
  rows.insert(rows.end(), every_run.begin(), every_run.end());
  return rows;
}

std::vector<ReportRow> run_rows(const json& s, const ReportProvenance& p) {
  char wall[64] = "not recorded (report drawn again from the result folder)";
  if (p.wall_time_s) std::snprintf(wall, sizeof wall, "%.1f s", *p.wall_time_s);
  return {
      {"steps (gravity loading, all)", figure(s, "gravity_steps") + ", " + figure(s, "steps")},
      s.is_object() && s.contains("strength_reduction_trial_count")
          ? ReportRow{"strength-reduction trials", figure(s, "strength_reduction_trial_count")}
          : ReportRow{"shaking simulated", figure(s, "simulated_time_s") + " s"},
      {"energy balance error", figure(s, "energy_balance_error")},
      {"run started (UTC)", p.created_utc.empty() ? "?" : p.created_utc},
      {"wall time", wall},
      {"versions", "SlopeSPH " + p.code_version + ", result format " +
                       text_of(field(s, "format_version")) + ", " + p.plotting},
  };
}

}  // namespace

ReportText report_text(const json& scenario, const json& summary,
                       const ReportProvenance& provenance) {
  ReportText text;
  const json& name = field(summary, "scenario_name");
  text.title = "SlopeSPH screening report: " + (name.is_string() ? name.get<std::string>() : "?");
  text.scenario = scenario_rows(scenario);
  text.answers = answer_rows(summary);
  text.run = run_rows(summary, provenance);
  const json& job = field(summary, "job_id");
  if (job.is_string()) text.run.insert(text.run.begin(), ReportRow{"job", job.get<std::string>()});
  for (const json& warning : field(summary, "warnings")) {
    std::string line = text_of(field(warning, "code"));
    line.insert(0, 1, '[');  // (GCC 12 warns falsely on "[" + std::string&&)
    text.warnings.push_back(line + "] " + text_of(field(warning, "message")));
  }
  return text;
}

}  // namespace slopesph::plots
