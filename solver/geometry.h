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

// The square lattice that every part of the model shares, anchored at the polygon's lower-left
// corner: cell (i, j) is centred at origin + ((i + 1/2) dp, (j + 1/2) dp). It has every column
// whose centre lies inside the polygon's x-range and every row whose centre lies below its top, so
// each cell whose centre is inside the polygon is one of its cells, whatever the polygon's width
// and height in units of dp (a centre on the box's edge, to round-off, is outside).
struct Lattice {
  Vec2 origin;     // m, lower-left corner of the polygon's bounding box
  double spacing;  // m, dp
  long columns;    // at least 1
  long rows;       // at least 1
  double column_x(long i) const { return origin.x() + (static_cast<double>(i) + 0.5) * spacing; }
  double row_y(long j) const { return origin.y() + (static_cast<double>(j) + 0.5) * spacing; }
};
Lattice polygon_lattice(const Polygon& polygon, double spacing);

// The soil: the centres of the lattice cells that lie inside the polygon.
std::vector<Vec2> fill_lattice(const Polygon& polygon, double spacing);
// `layers` rows of fixed particles below the lattice's bottom edge, under every lattice column
// (the same x values as the soil's, bit for bit).
std::vector<Vec2> base_lattice(const Polygon& polygon, double spacing, int layers);

// Characteristic points of the model, used by the engineering summary.
struct Landmarks {
  Vec2 crest;            // m; slope: the crest edge, polygon: its highest vertex
  Vec2 toe;              // m; slope: the toe of the face, polygon: its lowest-left top vertex
  bool has_toe = false;  // parametric slopes only
};
Landmarks landmarks(const Geometry& geometry);

}  // namespace slopesph
