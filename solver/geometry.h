// Model geometry: the soil polygon (parametric slope of seed Figure 2 or a general polygon),
// the regular particle lattice inside it (seed Figure 3), and the rigid base beneath it.
#pragma once

#include <vector>

#include "solver/scenario.h"

namespace slopesph {

using Polygon = std::vector<Vec2>;

// Counter-clockwise: base (0,0) -> (W,0) -> crest top right -> crest edge -> toe -> top left.
Polygon slope_polygon(const SlopeGeometry& slope);
Polygon soil_polygon(const Geometry& geometry);

double signed_area(const Polygon& polygon);  // m^2, positive when counter-clockwise
bool point_in_polygon(const Vec2& point, const Polygon& polygon);
// True when no two non-adjacent edges meet and the area is not zero.
bool is_simple_polygon(const Polygon& polygon);

struct BoundingBox {
  Vec2 min, max;
};
BoundingBox bounding_box(const Polygon& polygon);

// Cell centres of a square lattice of `spacing` anchored at the polygon's lower-left corner.
std::vector<Vec2> fill_lattice(const Polygon& polygon, double spacing);
// `layers` rows of fixed particles below y_min, under every lattice column of the bounding box.
std::vector<Vec2> base_lattice(const Polygon& polygon, double spacing, int layers);

// Characteristic points of the model, used by the engineering summary.
struct Landmarks {
  Vec2 crest;            // m; slope: the crest edge, polygon: its highest vertex
  Vec2 toe;              // m; slope: the toe of the face, polygon: its lowest-left top vertex
  bool has_toe = false;  // parametric slopes only
};
Landmarks landmarks(const Geometry& geometry);

}  // namespace slopesph
