#include "solver/geometry.h"

#include <algorithm>
#include <cmath>

namespace slopesph {

Polygon slope_polygon(const SlopeGeometry& s) {
  const double face_run = s.height / std::tan(s.face_angle);
  const double width = s.toe_width + face_run + s.crest_width;
  const double toe_y = s.foundation_depth;
  const double crest_y = s.foundation_depth + s.height;
  return {{0.0, 0.0},           {width, 0.0}, {width, crest_y}, {s.toe_width + face_run, crest_y},
          {s.toe_width, toe_y}, {0.0, toe_y}};
}

Polygon soil_polygon(const Geometry& geometry) {
  return geometry.type == Geometry::Type::slope ? slope_polygon(geometry.slope) : geometry.vertices;
}

double signed_area(const Polygon& p) {
  double twice = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2& a = p[i];
    const Vec2& b = p[(i + 1) % p.size()];
    twice += a.x() * b.y() - b.x() * a.y();
  }
  return 0.5 * twice;
}

bool point_in_polygon(const Vec2& q, const Polygon& p) {
  bool inside = false;
  for (std::size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) {
    const bool crosses = (p[i].y() > q.y()) != (p[j].y() > q.y());
    if (crosses) {
      const double x_cross =
          p[j].x() + (q.y() - p[j].y()) * (p[i].x() - p[j].x()) / (p[i].y() - p[j].y());
      if (q.x() < x_cross) inside = !inside;
    }
  }
  return inside;
}

namespace {

double cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

bool on_segment(const Vec2& a, const Vec2& b, const Vec2& q) {
  return std::min(a.x(), b.x()) <= q.x() && q.x() <= std::max(a.x(), b.x()) &&
         std::min(a.y(), b.y()) <= q.y() && q.y() <= std::max(a.y(), b.y());
}

bool segments_intersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double d1 = cross(c, d, a), d2 = cross(c, d, b);
  const double d3 = cross(a, b, c), d4 = cross(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
    return true;
  return (d1 == 0 && on_segment(c, d, a)) || (d2 == 0 && on_segment(c, d, b)) ||
         (d3 == 0 && on_segment(a, b, c)) || (d4 == 0 && on_segment(a, b, d));
}

}  // namespace

bool is_simple_polygon(const Polygon& p) {
  const std::size_t n = p.size();
  if (n < 3 || std::abs(signed_area(p)) <= 0.0) return false;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
      if (adjacent) continue;
      if (segments_intersect(p[i], p[(i + 1) % n], p[j], p[(j + 1) % n])) return false;
    }
  }
  return true;
}

BoundingBox bounding_box(const Polygon& p) {
  BoundingBox box{p.front(), p.front()};
  for (const Vec2& v : p) {
    box.min = box.min.cwiseMin(v);
    box.max = box.max.cwiseMax(v);
  }
  return box;
}

namespace {

// Cells along `extent` m whose centres (k + 1/2) dp fall short of its end: k < extent / dp - 1/2.
// The 1e-9 dp margin puts a centre that falls on the end (to round-off) outside, as
// point_in_polygon does for a centre on the edge.
long cells_along(double extent, double spacing) {
  const long cells = std::lround(std::ceil(extent / spacing - 0.5 - 1e-9));
  return std::max(1L, cells);
}

}  // namespace

Lattice polygon_lattice(const Polygon& polygon, double spacing) {
  const BoundingBox box = bounding_box(polygon);
  return {box.min, spacing, cells_along(box.max.x() - box.min.x(), spacing),
          cells_along(box.max.y() - box.min.y(), spacing)};
}

std::vector<Vec2> fill_lattice(const Polygon& polygon, double spacing) {
  const Lattice lattice = polygon_lattice(polygon, spacing);
  std::vector<Vec2> points;
  for (long j = 0; j < lattice.rows; ++j) {
    for (long i = 0; i < lattice.columns; ++i) {
      const Vec2 q(lattice.column_x(i), lattice.row_y(j));
      if (point_in_polygon(q, polygon)) points.push_back(q);
    }
  }
  return points;
}

std::vector<Vec2> base_lattice(const Polygon& polygon, double spacing, int layers) {
  const Lattice lattice = polygon_lattice(polygon, spacing);
  std::vector<Vec2> points;
  for (int k = 0; k < layers; ++k) {
    for (long i = 0; i < lattice.columns; ++i) {
      points.emplace_back(lattice.column_x(i),
                          lattice.origin.y() - (static_cast<double>(k) + 0.5) * spacing);
    }
  }
  return points;
}

Landmarks landmarks(const Geometry& geometry) {
  if (geometry.type == Geometry::Type::slope) {
    const Polygon p = slope_polygon(geometry.slope);
    return {p[3], p[4], true};
  }
  const Polygon& p = geometry.vertices;
  Vec2 crest = p.front();
  for (const Vec2& v : p)
    if (v.y() > crest.y()) crest = v;
  return {crest, crest, false};
}

}  // namespace slopesph
