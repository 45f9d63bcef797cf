#include "solver/materials.h"

#include <algorithm>

#include "solver/geometry.h"

namespace slopesph {

SoilModel soil_model(const Material& m) {
  const ElasticConstants elastic = elastic_constants(m);
  return {elastic,
          MohrCoulomb(elastic, {m.cohesion_peak, m.friction_angle_peak},
                      {m.cohesion_residual, m.friction_angle_residual}, m.dilation_angle,
                      {m.tensile_strength, m.softening_plastic_strain}),
          lateral_stress_ratio(m), p_wave_speed(m)};
}

std::vector<SoilModel> soil_models(const Scenario& s) {
  std::vector<SoilModel> models;
  models.reserve(s.materials.size());
  for (const Material& m : s.materials) models.push_back(soil_model(m));
  return models;
}

namespace {

bool zone_contains(const MaterialZone& zone, const Vec2& point) {
  if (!zone.vertices.empty()) return point_in_polygon(point, zone.vertices);
  return zone.bottom <= point.y() && point.y() < zone.top;
}

}  // namespace

MaterialIndex material_at(const Scenario& s, const Vec2& point) {
  MaterialIndex index = 0;
  for (const MaterialZone& zone : s.material_zones)
    if (zone_contains(zone, point)) index = static_cast<MaterialIndex>(zone.material);
  return index;
}

double fastest_p_wave_speed(const Scenario& s) {
  double fastest = 0.0;
  for (const Material& m : s.materials) fastest = std::max(fastest, p_wave_speed(m));
  return fastest;  // m/s
}

}  // namespace slopesph
