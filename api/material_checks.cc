#include "api/material_checks.h"

#include <limits>
#include <set>

#include "solver/geometry.h"

namespace slopesph::api {

namespace {

double degrees(double radians) { return radians * 180.0 / kPi; }

void check_zones(const Scenario& s, std::vector<FieldError>& errors) {
  for (std::size_t i = 0; i < s.material_zones.size(); ++i) {
    const MaterialZone& zone = s.material_zones[i];
    const std::string pointer = "/material_zones/" + std::to_string(i);
    if (zone.material >= s.materials.size())
      errors.push_back({pointer + "/material", "names no material of `materials`"});
    if (zone.vertices.empty() && !(zone.bottom < zone.top))
      errors.push_back({pointer + "/elevation_range_m",
                        "must be [bottom, top] with bottom < top, got [" + format_number(zone.bottom) +
                            ", " + format_number(zone.top) + "]"});
    if (!zone.vertices.empty() && !is_simple_polygon(zone.vertices))
      errors.push_back({pointer + "/vertices_m",
                        "is not a simple polygon: two edges cross or touch, or the area is zero"});
  }
}

}  // namespace

void check_strength_drop(const Material& m, const std::string& pointer,
                         std::vector<FieldError>& errors) {
  if (m.cohesion_residual > m.cohesion_peak)
    errors.push_back({pointer + "/cohesion_residual_pa",
                      "must not exceed cohesion_peak_pa (" + format_number(m.cohesion_peak) +
                          " Pa): the strength drops from peak to residual"});
  if (m.friction_angle_residual > m.friction_angle_peak + 1e-12)
    errors.push_back({pointer + "/friction_angle_residual_deg",
                      "must not exceed friction_angle_peak_deg (" +
                          format_number(degrees(m.friction_angle_peak)) +
                          " deg): the strength drops from peak to residual"});
}

void check_dilation(const Material& m, const std::string& pointer, std::vector<FieldError>& errors) {
  const double friction = std::min(m.friction_angle_peak, m.friction_angle_residual);
  if (m.dilation_angle > friction + 1e-12)
    errors.push_back({pointer + "/dilation_angle_deg",
                      "must not exceed the friction angles (" + format_number(degrees(friction)) +
                          " deg here): a dilation above friction creates energy"});
}

void check_material_list(const Scenario& s, const nlohmann::json& walked,
                         std::vector<FieldError>& errors) {
  if (!walked.contains("materials")) return;
  std::set<std::string> names;
  for (std::size_t i = 0; i < s.materials.size(); ++i) {
    const std::string pointer = "/materials/" + std::to_string(i);
    const Material& m = s.materials[i];
    if (!names.insert(m.name).second)
      errors.push_back({pointer + "/name", "repeats the material name \"" + m.name + "\""});
    check_strength_drop(m, pointer, errors);
    check_dilation(m, pointer, errors);
  }
  check_zones(s, errors);
}

void check_material_forms(const nlohmann::json& document, std::vector<FieldError>& errors) {
  if (!document.is_object() || !document.contains("materials")) {
    if (document.is_object() && document.contains("material_zones"))
      errors.push_back({"/material_zones", "places the soils of `materials`, which is absent"});
    return;
  }
  if (document.contains("material"))
    errors.push_back({"/materials",
                      "give either `material` (one soil) or `materials` (several), not both"});
}

}  // namespace slopesph::api
