#include "api/water_table_checks.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "solver/geometry.h"
#include "solver/pore_pressure.h"

namespace slopesph::api {

namespace {

// The highest point of the soil on the vertical line at x (m), -infinity where there is none.
double ground_height(const Polygon& outline, double x) {
  double top = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < outline.size(); ++i) {
    const Vec2& a = outline[i];
    const Vec2& b = outline[(i + 1) % outline.size()];
    if ((a.x() <= x) == (b.x() <= x)) continue;  // half-open: vertical edges do not count
    top = std::max(top, a.y() + (x - a.x()) * (b.y() - a.y()) / (b.x() - a.x()));
  }
  return top;
}

void check_line_shape(const WaterTable& w, const BoundingBox& box,
                      std::vector<FieldError>& errors) {
  for (std::size_t k = 1; k < w.vertices.size(); ++k)
    if (!(w.vertices[k].x() > w.vertices[k - 1].x()))
      errors.push_back({"/water_table/vertices_m/" + std::to_string(k),
                        "x must increase along the line: " + format_number(w.vertices[k].x()) +
                            " m follows " + format_number(w.vertices[k - 1].x()) + " m"});
  if (w.vertices.front().x() > box.min.x() || w.vertices.back().x() < box.max.x())
    errors.push_back(
        {"/water_table/vertices_m", "must span the soil, from x = " + format_number(box.min.x()) +
                                        " m to x = " + format_number(box.max.x()) + " m; it runs from " +
                                        format_number(w.vertices.front().x()) + " m to " +
                                        format_number(w.vertices.back().x()) + " m"});
}

// Both are piecewise linear: comparing them just beside every vertex of either covers every x.
void check_below_ground(const WaterTable& w, const Polygon& outline, const BoundingBox& box,
                        std::vector<FieldError>& errors) {
  std::vector<double> xs;
  for (const Vec2& v : w.vertices) xs.push_back(v.x());
  for (const Vec2& v : outline) xs.push_back(v.x());
  const double width = box.max.x() - box.min.x();
  const double step = 1e-9 * width, tolerance = 1e-9 * std::max(width, box.max.y() - box.min.y());
  for (const double vertex : xs) {
    for (const double x : {vertex - step, vertex + step}) {
      if (x <= box.min.x() || x >= box.max.x()) continue;
      const double line = phreatic_height(w, x), ground = ground_height(outline, x);
      if (line <= ground + tolerance) continue;
      errors.push_back(
          {"/water_table/vertices_m", "rises above the ground surface near x = " + format_number(vertex) +
                                          " m (line at y = " + format_number(line) + " m, ground at " +
                                          format_number(ground) + " m): ponded water is not modelled"});
      return;
    }
  }
}

void check_saturated_densities(const Scenario& s, const nlohmann::json& walked,
                               std::vector<FieldError>& errors) {
  const bool listed = walked.contains("materials");
  for (std::size_t i = 0; i < s.materials.size(); ++i) {
    const Material& m = s.materials[i];
    const std::string pointer =
        (listed ? "/materials/" + std::to_string(i) : std::string("/material")) +
        "/saturated_density_kg_m3";
    if (saturated_density(m) < m.density)
      errors.push_back({pointer, "must not be below density_kg_m3 (" + format_number(m.density) +
                                     " kg/m^3): water fills the pores below the line"});
  }
}

}  // namespace

void check_water_table(const Scenario& s, const nlohmann::json& walked,
                       std::vector<FieldError>& errors) {
  check_saturated_densities(s, walked, errors);
  if (!has_water_table(s)) return;
  const Polygon outline = soil_polygon(s.geometry);
  const BoundingBox box = bounding_box(outline);
  const std::size_t before = errors.size();
  check_line_shape(s.water_table, box, errors);
  if (errors.size() == before) check_below_ground(s.water_table, outline, box, errors);
}

}  // namespace slopesph::api
