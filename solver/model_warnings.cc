#include "solver/model_warnings.h"

#include <algorithm>
#include <sstream>
#include <string>

#include "solver/geometry.h"
#include "solver/materials.h"
#include "solver/pore_pressure.h"

namespace slopesph {

namespace {

std::string number(double value) {
  std::ostringstream s;
  s.precision(4);
  s << value;
  return s.str();
}

// Zones that decide the material of no soil particle (materials.h: the last zone holding a
// particle's starting point decides), each named by its pointer in the document.
void empty_zones(const Scenario& s, const std::vector<Vec2>& soil, std::vector<Warning>& out) {
  std::vector<long> placed(s.material_zones.size(), 0);
  for (const Vec2& x : soil) {
    const long zone = zone_at(s, x);
    if (zone >= 0) ++placed[static_cast<std::size_t>(zone)];
  }
  for (std::size_t i = 0; i < s.material_zones.size(); ++i) {
    if (placed[i] > 0) continue;
    const long held = std::count_if(soil.begin(), soil.end(), [&](const Vec2& x) {
      return zone_contains(s.material_zones[i], x);
    });
    const MaterialZone& zone = s.material_zones[i];
    const std::string why =
        held > 0 ? "the " + std::to_string(held) +
                       " particles it holds all lie in later zones, which decide their material"
                 : "it holds none of the soil's lattice points at dp = " +
                       number(s.discretization.particle_spacing) +
                       " m (it lies outside the soil or above the ground, or is thinner than "
                       "the spacing)";
    out.push_back({"material_zone_empty", "material zone /material_zones/" + std::to_string(i) +
                                              " (material \"" + s.materials.at(zone.material).name +
                                              "\") places no particle: " + why +
                                              "; no soil takes its material from it"});
  }
}

void empty_water_table(const Scenario& s, const std::vector<Vec2>& soil,
                       std::vector<Warning>& out) {
  if (!has_water_table(s)) return;
  const bool wet = std::any_of(soil.begin(), soil.end(), [&](const Vec2& x) {
    return pressure_head(s.water_table, x) > 0.0;
  });
  if (wet) return;
  out.push_back({"water_table_empty",
                 "no particle lies below the water table (/water_table/vertices_m): the line "
                 "runs under the soil or at its base, so the run is of dry ground, with no pore "
                 "pressure and no saturated density; raise the line or leave water_table out"});
}

void thin_part(const std::string& what, double size, double least, double dp, std::string& parts) {
  if (!(size < least)) return;
  parts += (parts.empty() ? "" : "; ") + what + " " + number(size) + " m (" + number(size / dp) +
           " particle spacings, below " + number(least / dp) + ")";
}

void under_resolved(const Scenario& s, std::vector<Warning>& out) {
  const double dp = s.discretization.particle_spacing;
  const double thinnest = kThinnestPartSpacings * dp;
  std::string parts;
  if (s.geometry.type == Geometry::Type::slope) {
    const SlopeGeometry& g = s.geometry.slope;
    const double lowest_face =
        kLowestFaceSmoothingLengths * s.discretization.smoothing_length_ratio * dp;
    thin_part("the face height (geometry.height_m)", g.height, lowest_face, dp, parts);
    thin_part("the foundation (geometry.foundation_depth_m)", g.foundation_depth, thinnest, dp,
              parts);
    thin_part("the toe platform (geometry.toe_width_m)", g.toe_width, thinnest, dp, parts);
    thin_part("the crest platform (geometry.crest_width_m)", g.crest_width, thinnest, dp, parts);
  } else {
    const BoundingBox box = bounding_box(soil_polygon(s.geometry));
    thin_part("the soil's height (geometry.vertices_m)", box.max.y() - box.min.y(), thinnest, dp,
              parts);
  }
  if (parts.empty()) return;
  out.push_back({"geometry_under_resolved",
                 "the particle spacing dp = " + number(dp) +
                     " m cannot resolve the geometry: " + parts +
                     "; a part fewer than two particles across has no gradient across it, and a "
                     "face lower than two kernel supports cannot hold a slip surface with soil "
                     "above and below it; use a smaller particle_spacing_m"});
}

}  // namespace

std::vector<Warning> model_warnings(const Scenario& s) {
  std::vector<Warning> warnings;
  under_resolved(s, warnings);
  if (s.material_zones.empty() && !has_water_table(s)) return warnings;
  const std::vector<Vec2> soil =
      fill_lattice(soil_polygon(s.geometry), s.discretization.particle_spacing);
  empty_zones(s, soil, warnings);
  empty_water_table(s, soil, warnings);
  return warnings;
}

}  // namespace slopesph
