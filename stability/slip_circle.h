// A circular slip surface cut through the soil section, and the vertical slices of the soil above
// it (the method of slices; Duncan & Wright 2014, Soil Strength and Slope Stability, ch. 6).
#pragma once

#include <optional>
#include <vector>

#include "solver/geometry.h"

namespace slopesph::stability {

struct SlipCircle {
  Vec2 centre;    // m
  double radius;  // m
};

// The soil polygon with what the slicing needs precomputed: its orientation (for the outward
// normals that tell the ground surface from the rigid base) and its extent (a vertical edge on
// its left or right side is a side wall of the model; one inside is a vertical cut).
struct SoilSection {
  Polygon outline;
  bool counter_clockwise = true;
  BoundingBox box;
};
SoilSection soil_section(const Geometry& geometry);

// The vertical extent of soil on the line x = const, as [bottom, top] intervals, bottom first.
struct Interval {
  double bottom, top;  // m
};
std::vector<Interval> soil_column(const SoilSection& section, double x);

// One slice: a column of soil between the slip surface and the ground, over [x - b/2, x + b/2].
struct Slice {
  double x;           // m, middle of the slice
  double width;       // m, b
  double area;        // m^2 per m run: the weight is unit weight times it
  double base_y;      // m, the slip surface's mean height over the slice
  double base_slope;  // -, dy/dx of the base's chord (Duncan & Wright: each base is a chord)
  double centroid_y;  // m, height of the slice's centre of mass (the pseudo-static force's line)
};

struct SlipMass {
  std::vector<Slice> slices;
  Vec2 entry, exit;  // m, where the circle leaves the ground surface, right and left
};

// The soil above the lower half of the circle, cut into `slice_count` slices of equal width
// between the circle's outermost crossings of the ground surface. nullopt when the circle is not
// an admissible slip surface: it misses the soil or lies within it; it crosses a side wall or the
// rigid base (the model's base is fixed, so nothing slides through it); the ends of its lower half
// lie in soil (the mechanism would need the upper half of the circle); a slice's base lies in air
// below soil (an overhang); or the mass is thinner than `minimum_depth` everywhere.
std::optional<SlipMass> slice_slip_mass(const SoilSection& section, const SlipCircle& circle,
                                        int slice_count, double minimum_depth);

}  // namespace slopesph::stability
