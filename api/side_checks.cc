#include "api/side_checks.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "api/scenario_json.h"
#include "solver/geometry.h"

namespace slopesph::api {

namespace {

// The soil along the vertical line x, as runs of lattice rows [first, last] (a polygon may cross
// the line several times): the rows whose centres lie between two crossings of the outline.
using Runs = std::vector<std::pair<long, long>>;

Runs soil_rows(const Polygon& outline, const Lattice& lattice, double x) {
  std::vector<double> crossings;
  for (std::size_t i = 0; i < outline.size(); ++i) {
    const Vec2& a = outline[i];
    const Vec2& b = outline[(i + 1) % outline.size()];
    if ((a.x() <= x) == (b.x() <= x)) continue;  // half-open: vertical edges do not count
    crossings.push_back(a.y() + (x - a.x()) * (b.y() - a.y()) / (b.x() - a.x()));
  }
  std::sort(crossings.begin(), crossings.end());
  Runs runs;
  const double dp = lattice.spacing;
  for (std::size_t k = 0; k + 1 < crossings.size(); k += 2) {
    // Row j's centre is origin + (j + 1/2) dp; it is soil when strictly between the crossings.
    const long first =
        static_cast<long>(std::floor((crossings[k] - lattice.origin.y()) / dp + 0.5));
    const long last =
        static_cast<long>(std::ceil((crossings[k + 1] - lattice.origin.y()) / dp - 0.5)) - 1;
    if (first <= last) runs.emplace_back(first, last);
  }
  return runs;
}

std::string describe_runs(const Runs& runs, const Lattice& lattice) {
  if (runs.empty()) return "no soil";
  std::string text;
  for (const auto& [first, last] : runs) {
    const double bottom = lattice.origin.y() + static_cast<double>(first) * lattice.spacing;
    const double top = lattice.origin.y() + static_cast<double>(last + 1) * lattice.spacing;
    text += (text.empty() ? "soil from y = " : " and from y = ") + format_number(bottom) +
            " m to " + format_number(top) + " m";
  }
  return text;
}

// Periodic sides put the right column's ghosts beside the left column and the left's beside the
// right (boundaries.h): that is the model of a laterally infinite layer only when both outer
// columns hold the same soil rows. A slope (toe and crest at different heights) never does.
void check_periodic(const Polygon& outline, double dp, std::vector<FieldError>& errors) {
  const Lattice lattice = polygon_lattice(outline, dp);
  const Runs left = soil_rows(outline, lattice, lattice.column_x(0));
  const Runs right = soil_rows(outline, lattice, lattice.column_x(lattice.columns - 1));
  if (left == right) return;
  errors.push_back({"/discretization/side_boundary",
                    "\"periodic\" repeats the model sideways, which needs the same column of soil "
                    "at both sides (level ground), but the left side column holds " +
                        describe_runs(left, lattice) + " and the right one " +
                        describe_runs(right, lattice) +
                        "; use \"roller\" or \"free_field\" for a slope"});
}

// A free-field column is a level site standing beside a vertical side, from the base up
// (free_field.h). An edge is vertical at the side when both its ends lie within dp/2 of the
// outline's extreme x (the outer lattice column then holds it whole), and it stands on the base
// when its lower end is within dp/2 of the outline's lowest y, where the rigid base lies.
bool has_vertical_side(const Polygon& outline, double side_x, double base_y, double dp) {
  const double tolerance = 0.5 * dp;
  for (std::size_t i = 0; i < outline.size(); ++i) {
    const Vec2& a = outline[i];
    const Vec2& b = outline[(i + 1) % outline.size()];
    const bool at_side =
        std::abs(a.x() - side_x) <= tolerance && std::abs(b.x() - side_x) <= tolerance;
    if (at_side && std::abs(a.y() - b.y()) > 0.0 && std::min(a.y(), b.y()) <= base_y + tolerance)
      return true;
  }
  return false;
}

void check_free_field(const Polygon& outline, double dp, std::vector<FieldError>& errors) {
  const BoundingBox box = bounding_box(outline);
  for (const auto& [name, x] : {std::pair{"left", box.min.x()}, std::pair{"right", box.max.x()}}) {
    if (has_vertical_side(outline, x, box.min.y(), dp)) continue;
    errors.push_back({"/discretization/side_boundary",
                      std::string("\"free_field\" needs vertical sides standing on the base, for "
                                  "the free-field column beside each, but the outline has no "
                                  "vertical edge at its ") +
                          name + " side (x = " + format_number(x) +
                          " m, from the base at y = " + format_number(box.min.y()) +
                          " m): make that side vertical or use \"roller\""});
  }
}

}  // namespace

void check_side_boundary(const Scenario& s, const nlohmann::json&,
                         std::vector<FieldError>& errors) {
  const Polygon outline = soil_polygon(s.geometry);
  const double dp = s.discretization.particle_spacing;
  switch (s.discretization.side_boundary) {
    case SideBoundary::periodic:
      check_periodic(outline, dp, errors);
      break;
    case SideBoundary::free_field:
      check_free_field(outline, dp, errors);
      break;
    case SideBoundary::roller:
      break;  // a wall holds whatever soil reaches it; a slanted side is a free face beside it
  }
}

}  // namespace slopesph::api
