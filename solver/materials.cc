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

bool zone_contains(const MaterialZone& zone, const Vec2& point) {
  if (!zone.vertices.empty()) return point_in_polygon(point, zone.vertices);
  return zone.bottom <= point.y() && point.y() < zone.top;
}

long zone_at(const Scenario& s, const Vec2& point) {
  for (std::size_t i = s.material_zones.size(); i-- > 0;)
    if (zone_contains(s.material_zones[i], point)) return static_cast<long>(i);
  return -1;
}

MaterialIndex material_at(const Scenario& s, const Vec2& point) {
  const long zone = zone_at(s, point);
  return zone < 0 ? 0 : s.material_zones[static_cast<std::size_t>(zone)].material;
}

double fastest_p_wave_speed(const Scenario& s) {
  double fastest = 0.0;
  for (const Material& m : s.materials) fastest = std::max(fastest, p_wave_speed(m));
  return fastest;  // m/s
}

}  // namespace slopesph
