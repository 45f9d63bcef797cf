// A circular slip surface cut through the soil section, and the vertical slices of the soil above
// it (the method of slices; Duncan & Wright 2014, Soil Strength and Slope Stability, ch. 6).
#pragma once

#include <vector>

#include "solver/geometry.h"
#include "solver/scenario.h"

namespace slopesph::stability {

struct SlipCircle {
  Vec2 centre;    // m
  double radius;  // m
};

// The soil polygon with what the slicing needs precomputed: its orientation (for the outward
// normals that tell the ground surface from the rigid base) and its extent (a vertical edge on
// its left or right side is a side wall of the model; one inside is a vertical cut).
// The water table, if any, splits each slice into soil above and below it (solver/pore_pressure.h).
// `columns` finds the edges over an x without visiting the others: a search cuts some 10^7
// columns, and a surveyed outline of 1000 vertices made visiting every edge 98 % of the work.
struct EdgeBuckets {
  double x_min = 0.0, width = 1.0;        // m: bucket k covers [x_min + k width, + width)
  std::vector<std::vector<int>> buckets;  // the edges (by first vertex) whose x-range meets each
};
struct SoilSection {
  Polygon outline;
  bool counter_clockwise = true;
  BoundingBox box;
  WaterTable water;  // no vertices: dry ground
  EdgeBuckets columns;
};
SoilSection soil_section(const Geometry& geometry, const WaterTable& water = {});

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
  double centroid_y;  // m, height of the centroid of its area
  // Below the water table (zero in dry ground): the part of the area below the phreatic line at
  // the slice's middle and the height of its centroid, and the pressure head at the middle of the
  // base (m of water; pore_pressure.h, the SPH run's definition).
  double submerged_area = 0.0;        // m^2 per m run
  double submerged_centroid_y = 0.0;  // m
  double base_head = 0.0;             // m
};

struct SlipMass {
  std::vector<Slice> slices;
  Vec2 entry, exit;  // m, where the circle leaves the ground surface, right and left
};

// The slip masses a circle cuts: each piece of the circle's lower half that runs through soil
// from one crossing of the ground surface to the next, with the soil above it, cut into
// `slice_count` slices of equal width. Each piece is a mass of its own (a toe circle of a steep
// face that dips again into the toe platform in front of the face cuts two: the mass above the
// face and a sliver of the platform; the first is Taylor's toe circle, whose slip surface ends at
// the face). Not a mass: a piece that runs through a side wall or the rigid base (the model's
// base is fixed, so nothing slides through it); one that would continue into the upper half of
// the circle (its base would overhang); one with a slice whose base lies in air below soil (an
// overhang); one thinner than `minimum_depth` everywhere. Empty when the circle cuts no mass.
std::vector<SlipMass> slip_masses(const SoilSection& section, const SlipCircle& circle,
                                  int slice_count, double minimum_depth);

}  // namespace slopesph::stability
