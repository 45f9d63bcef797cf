#include "stability/slip_circle.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "solver/pore_pressure.h"

namespace slopesph::stability {

namespace {

// As many buckets as edges over the outline's width. The bucket of an x is a rounded, clamped
// (x - x_min) / width, which never decreases with x: an edge crossing x (its x-range holds x) is
// in x's bucket, so a column finds the very crossings that visiting every edge finds.
std::size_t bucket_of(const EdgeBuckets& index, double x) {
  const double k = std::floor((x - index.x_min) / index.width);
  if (!(k > 0.0)) return 0;  // NaN too
  return std::min(static_cast<std::size_t>(std::min(k, 1e18)), index.buckets.size() - 1);
}

EdgeBuckets edge_buckets(const Polygon& p, const BoundingBox& box) {
  EdgeBuckets index;
  const double span = box.max.x() - box.min.x();
  index.x_min = box.min.x();
  index.width = span > 0.0 ? span / static_cast<double>(p.size()) : 1.0;
  index.buckets.resize(std::max<std::size_t>(p.size(), 1));
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double a = p[i].x(), b = p[(i + 1) % p.size()].x();
    if (a == b) continue;  // a vertical edge crosses no column
    for (std::size_t k = bucket_of(index, std::min(a, b)); k <= bucket_of(index, std::max(a, b)); ++k)
      index.buckets[k].push_back(static_cast<int>(i));
  }
  return index;
}

}  // namespace

SoilSection soil_section(const Geometry& geometry, const WaterTable& water) {
  SoilSection section{soil_polygon(geometry), true, {}, water, {}};
  section.counter_clockwise = signed_area(section.outline) > 0.0;
  section.box = bounding_box(section.outline);
  section.columns = edge_buckets(section.outline, section.box);
  return section;
}

std::vector<Interval> soil_column(const SoilSection& section, double x) {
  const Polygon& p = section.outline;
  std::vector<double> crossings;
  for (const int i : section.columns.buckets[bucket_of(section.columns, x)]) {
    const Vec2& a = p[static_cast<std::size_t>(i)];
    const Vec2& b = p[(static_cast<std::size_t>(i) + 1) % p.size()];
    // Half-open in x, so a vertex on the line counts once and a vertical edge not at all.
    if ((a.x() <= x) == (b.x() <= x)) continue;
    crossings.push_back(a.y() + (x - a.x()) * (b.y() - a.y()) / (b.x() - a.x()));
  }
  std::sort(crossings.begin(), crossings.end());
  std::vector<Interval> column;
  for (std::size_t k = 0; k + 1 < crossings.size(); k += 2)
    column.push_back({crossings[k], crossings[k + 1]});
  return column;
}

namespace {

struct Crossing {
  Vec2 point;
  bool through_ground;  // on an edge whose outward normal points up: the ground surface
};

// The points where the lower half of the circle (y <= centre y) meets the outline's edges.
std::vector<Crossing> lower_arc_crossings(const SoilSection& section, const SlipCircle& circle) {
  const Polygon& p = section.outline;
  std::vector<Crossing> crossings;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2& a = p[i];
    const Vec2 d = p[(i + 1) % p.size()] - a;
    // |a + t d - centre|^2 = R^2, 0 <= t < 1 (half-open: a shared vertex counts once).
    const Vec2 f = a - circle.centre;
    const double qa = d.squaredNorm(), qb = 2.0 * f.dot(d);
    const double qc = f.squaredNorm() - circle.radius * circle.radius;
    const double discriminant = qb * qb - 4.0 * qa * qc;
    if (discriminant < 0.0 || qa <= 0.0) continue;
    // The outward normal of a counter-clockwise edge is (dy, -dx).
    const double normal_y = section.counter_clockwise ? -d.x() : d.x();
    const bool side_wall = d.x() == 0.0 && (a.x() == section.box.min.x() || a.x() == section.box.max.x());
    const bool ground = normal_y > 0.0 || (d.x() == 0.0 && !side_wall);
    for (const double sign : {-1.0, 1.0}) {
      const double t = (-qb + sign * std::sqrt(discriminant)) / (2.0 * qa);
      if (t < 0.0 || t >= 1.0) continue;
      const Vec2 q = a + t * d;
      if (q.y() <= circle.centre.y()) crossings.push_back({q, ground});
    }
  }
  return crossings;
}

// Soil above height y in the column, and the height of its centre of mass.
struct ColumnAbove {
  double length = 0.0;   // m
  double moment = 0.0;   // m^2, integral of y over the soil above
  bool base_in_soil = false;
};

ColumnAbove column_above(const std::vector<Interval>& column, double y) {
  ColumnAbove above;
  for (const Interval& interval : column) {
    if (interval.top <= y) continue;
    const double bottom = std::max(interval.bottom, y);
    above.length += interval.top - bottom;
    above.moment += 0.5 * (interval.top * interval.top - bottom * bottom);
    if (interval.bottom <= y) above.base_in_soil = true;
  }
  return above;
}

// The same for the soil between y and the phreatic height `line` (nothing where line <= y).
ColumnAbove column_between(const std::vector<Interval>& column, double y, double line) {
  std::vector<Interval> below;
  for (const Interval& interval : column)
    if (interval.bottom < line) below.push_back({interval.bottom, std::min(interval.top, line)});
  return column_above(below, y);
}

struct SliceSpan {
  double middle, width;  // m
};

// About `count` slices of equal width over [from, to], with a slice boundary at every outline
// vertex in between (the crest edge, the toe): the ground is then straight over each slice and
// the midpoint heights give its area exactly; only the arc's curvature is approximated.
std::vector<SliceSpan> slice_spans(const Polygon& outline, double from, double to, int count) {
  std::vector<double> breaks{from, to};
  for (const Vec2& vertex : outline)
    if (vertex.x() > from && vertex.x() < to) breaks.push_back(vertex.x());
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());
  const double nominal = (to - from) / count;
  std::vector<SliceSpan> spans;
  for (std::size_t k = 0; k + 1 < breaks.size(); ++k) {
    const double length = breaks[k + 1] - breaks[k];
    const int pieces = std::max(1, static_cast<int>(std::lround(length / nominal)));
    for (int i = 0; i < pieces; ++i)
      spans.push_back({breaks[k] + (i + 0.5) * length / pieces, length / pieces});
  }
  return spans;
}

// The lower arc over a slice: its mean height, exact (the integral of sqrt(R^2 - u^2) is
// (u sqrt(R^2 - u^2) + R^2 asin(u / R)) / 2), so that the slice's area is exact where the ground
// is straight; and its chord's slope. Midpoint values instead underestimate the base's length
// by up to a factor sqrt(2) where the arc turns vertical (a centre at the crest's height), which
// lowered the default slope's factor of safety by 0.3 % at 40 slices.
struct ArcSegment {
  double mean_y, chord_slope;
};

ArcSegment arc_segment(const SlipCircle& circle, const SliceSpan& span) {
  const double r = circle.radius;
  auto depth = [r](double u) { return std::sqrt(std::max(r * r - u * u, 0.0)); };
  auto integral = [r, &depth](double u) {
    return 0.5 * (u * depth(u) + r * r * std::asin(std::clamp(u / r, -1.0, 1.0)));
  };
  const double u0 = span.middle - 0.5 * span.width - circle.centre.x();
  const double u1 = span.middle + 0.5 * span.width - circle.centre.x();
  return {circle.centre.y() - (integral(u1) - integral(u0)) / span.width,
          (depth(u0) - depth(u1)) / span.width};
}

}  // namespace

namespace {

// The piece of the lower arc over [from.x, to.x], both ends on the ground surface, cut into
// slices; nullopt when a slice's base lies in air below soil (an overhang) or the piece is
// thinner than `minimum_depth` everywhere.
std::optional<SlipMass> slice_piece(const SoilSection& section, const SlipCircle& circle,
                                    const Vec2& from, const Vec2& to, int slice_count,
                                    double minimum_depth) {
  SlipMass mass{{}, to, from};
  double deepest = 0.0;
  for (const SliceSpan& span : slice_spans(section.outline, from.x(), to.x(), slice_count)) {
    const ArcSegment arc = arc_segment(circle, span);
    const std::vector<Interval> column = soil_column(section, span.middle);
    const ColumnAbove above = column_above(column, arc.mean_y);
    if (above.length <= 0.0) continue;  // a sliver where the chord runs above the ground
    // Soil above but not around the base: the arc runs in a gap under an overhang, not a
    // surface soil can slide on.
    if (!above.base_in_soil) return std::nullopt;
    deepest = std::max(deepest, above.length);
    Slice slice{span.middle, span.width, above.length * span.width, arc.mean_y,
                arc.chord_slope, above.moment / above.length};
    const ColumnAbove wet =
        column_between(column, arc.mean_y, phreatic_height(section.water, span.middle));
    if (wet.length > 0.0) {
      slice.submerged_area = wet.length * span.width;
      slice.submerged_centroid_y = wet.moment / wet.length;
    }
    slice.base_head = pressure_head(section.water, Vec2(span.middle, arc.mean_y));
    mass.slices.push_back(slice);
  }
  if (deepest < minimum_depth) return std::nullopt;
  return mass;
}

}  // namespace

std::vector<SlipMass> slip_masses(const SoilSection& section, const SlipCircle& circle,
                                  int slice_count, double minimum_depth) {
  std::vector<Crossing> crossings = lower_arc_crossings(section, circle);
  std::sort(crossings.begin(), crossings.end(),
            [](const Crossing& a, const Crossing& b) { return a.point.x() < b.point.x(); });
  std::vector<SlipMass> masses;
  // Between consecutive crossings the lower arc lies wholly in soil or wholly in air; the ends
  // of the lower half lie in air unless a piece runs on into the upper half (those pieces are
  // the ones the first and last crossings would bound on their outer sides, never formed here).
  for (std::size_t k = 0; k + 1 < crossings.size(); ++k) {
    const Vec2& from = crossings[k].point;
    const Vec2& to = crossings[k + 1].point;
    const double middle_x = 0.5 * (from.x() + to.x());
    const double u = middle_x - circle.centre.x();
    const double depth = std::sqrt(std::max(circle.radius * circle.radius - u * u, 0.0));
    const Vec2 middle(middle_x, circle.centre.y() - depth);
    if (!point_in_polygon(middle, section.outline)) continue;
    // A piece that runs through a side wall or the rigid base is held by the model's boundary.
    if (!crossings[k].through_ground || !crossings[k + 1].through_ground) continue;
    if (std::optional<SlipMass> mass =
            slice_piece(section, circle, from, to, slice_count, minimum_depth))
      masses.push_back(std::move(*mass));
  }
  return masses;
}

}  // namespace slopesph::stability
