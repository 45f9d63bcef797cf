// Model geometry: the default slope of seed Figure 2 (40 m high, 45 deg face, 30 m crest and toe,
// 10 m foundation), polygon predicates, and the particle lattice inside a polygon.
#include <cmath>

#include <gtest/gtest.h>

#include "solver/geometry.h"
#include "solver/particles.h"

namespace slopesph {
namespace {

// The default face angle is 0.785398163 rad, pi/4 to nine digits: the face run differs from 40 m
// by 3e-8 m, so landmark coordinates carry that much (1e-6 m tolerance).
constexpr double kLandmarkTolerance = 1e-6;  // m

void expect_point(const Vec2& actual, const Vec2& expected) {
  EXPECT_NEAR(actual.x(), expected.x(), kLandmarkTolerance);
  EXPECT_NEAR(actual.y(), expected.y(), kLandmarkTolerance);
}

TEST(Geometry, DefaultSlopePolygonAndLandmarks) {
  const Geometry g;  // the default slope
  const Polygon p = slope_polygon(g.slope);
  ASSERT_EQ(p.size(), 6u);
  // base (0,0) -> (100,0) -> crest top right (100,50) -> crest edge (70,50) -> toe (30,10) ->
  // (0,10)
  const Vec2 expected[6] = {{0, 0}, {100, 0}, {100, 50}, {70, 50}, {30, 10}, {0, 10}};
  for (int k = 0; k < 6; ++k) expect_point(p[static_cast<std::size_t>(k)], expected[k]);
  // Area: 100 x 10 foundation + 30 x 40 under the crest + the 40 x 40 / 2 face wedge.
  EXPECT_NEAR(signed_area(p), 3000.0, 40.0 * kLandmarkTolerance);  // counter-clockwise: positive
  EXPECT_TRUE(is_simple_polygon(p));
  const Landmarks marks = landmarks(g);
  EXPECT_TRUE(marks.has_toe);
  expect_point(marks.crest, {70, 50});
  expect_point(marks.toe, {30, 10});
  const BoundingBox box = bounding_box(p);
  expect_point(box.min, {0, 0});
  expect_point(box.max, {100, 50});
}

TEST(Geometry, DefaultSlopeParticleCounts) {
  // Issue 2: about 750 soil particles at 2 m and 12,000 at 0.5 m (area / dp^2 = 3000 / dp^2).
  // A lattice cell counts when its centre lies inside. The 45 deg face crosses exactly
  // 40 / dp cells, each cut in half through its centre, so the count differs from the area by at
  // most half of them: 10 at 2 m, 40 at 0.5 m.
  const Geometry g;
  const Polygon p = slope_polygon(g.slope);
  for (double dp : {2.0, 0.5}) {
    const double cells = 3000.0 / (dp * dp), cut = 40.0 / dp;
    const auto count = static_cast<double>(fill_lattice(p, dp).size());
    EXPECT_LE(std::abs(count - cells), 0.5 * cut) << "dp = " << dp;
  }
}

TEST(Geometry, ParticlesOfTheDefaultModelAtTwoMetres) {
  Scenario s;
  s.discretization.particle_spacing = 2.0;
  const Particles p = build_particles(s);
  EXPECT_EQ(p.real - p.soil, 3u * 50u);  // boundary_layers = 3 rows under the 50 columns
  for (std::size_t i = 0; i < p.soil; ++i) EXPECT_GT(p.position[i].y(), 0.0);
  for (std::size_t i = p.soil; i < p.real; ++i) EXPECT_LT(p.position[i].y(), 0.0);
  // Mass of a lattice cell, rho dp^2 per m of thickness (round-off tolerance).
  EXPECT_NEAR(p.mass.front(), s.materials[0].density * 4.0, 1e-9);
}

TEST(Geometry, SimplePolygons) {
  const Polygon square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const Polygon clockwise = {{0, 0}, {0, 1}, {1, 1}, {1, 0}};
  const Polygon l_shape = {{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 3}, {0, 3}};
  EXPECT_TRUE(is_simple_polygon(square));
  EXPECT_TRUE(is_simple_polygon(clockwise));
  EXPECT_TRUE(is_simple_polygon(l_shape));
  EXPECT_DOUBLE_EQ(signed_area(square), 1.0);
  EXPECT_DOUBLE_EQ(signed_area(clockwise), -1.0);
  EXPECT_DOUBLE_EQ(signed_area(l_shape), 6.0);
}

TEST(Geometry, NonSimplePolygons) {
  const Polygon bowtie = {{0, 0}, {1, 1}, {1, 0}, {0, 1}};  // edges cross
  const Polygon collinear = {{0, 0}, {1, 0}, {2, 0}};       // zero area
  const Polygon two = {{0, 0}, {1, 0}};
  // Two loops sharing the vertex (1, 1): non-adjacent edges meet there.
  const Polygon figure_eight = {{0, 0}, {2, 0}, {1, 1}, {2, 2}, {0, 2}, {1, 1}};
  // The vertex (2, 0) lies on the first edge.
  const Polygon touching = {{0, 0}, {4, 0}, {4, 4}, {2, 0}, {0, 4}};
  EXPECT_FALSE(is_simple_polygon(bowtie));
  EXPECT_FALSE(is_simple_polygon(collinear));
  EXPECT_FALSE(is_simple_polygon(two));
  EXPECT_FALSE(is_simple_polygon(figure_eight));
  EXPECT_FALSE(is_simple_polygon(touching));
}

TEST(Geometry, PointInPolygon) {
  const Polygon p = slope_polygon(SlopeGeometry{});
  EXPECT_TRUE(point_in_polygon({10, 5}, p));    // foundation
  EXPECT_TRUE(point_in_polygon({90, 45}, p));   // under the crest
  EXPECT_TRUE(point_in_polygon({50, 25}, p));   // below the face line y = x - 20
  EXPECT_FALSE(point_in_polygon({40, 40}, p));  // in the air in front of the face
  EXPECT_FALSE(point_in_polygon({10, 15}, p));  // above the toe platform
  EXPECT_FALSE(point_in_polygon({50, -1}, p));  // below the base
  EXPECT_FALSE(point_in_polygon({101, 20}, p));
}

TEST(Geometry, LatticeInsideAPolygon) {
  const Polygon l_shape = {{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 3}, {0, 3}};
  const double dp = 0.5;
  const std::vector<Vec2> points = fill_lattice(l_shape, dp);
  EXPECT_EQ(points.size(), 24u);  // area 6 m^2 / 0.25 m^2, no centre on an edge
  for (const Vec2& q : points) {
    EXPECT_TRUE(point_in_polygon(q, l_shape));
    // Cell centres (i + 1/2) dp from the lower-left corner; exact in binary.
    EXPECT_EQ(std::fmod(q.x(), dp), 0.25);
    EXPECT_EQ(std::fmod(q.y(), dp), 0.25);
  }
  const std::vector<Vec2> base = base_lattice(l_shape, dp, 3);
  EXPECT_EQ(base.size(), 3u * 8u);  // three rows under the eight columns of the bounding box
  for (const Vec2& q : base) EXPECT_LT(q.y(), 0.0);
  EXPECT_EQ(base.back().y(), -2.5 * dp);
}

TEST(Geometry, GeneralPolygonLandmarks) {
  Geometry g;
  g.type = Geometry::Type::polygon;
  g.vertices = {{0, 0}, {20, 0}, {20, 8}, {12, 8}, {4, 3}, {0, 3}};
  EXPECT_EQ(soil_polygon(g), g.vertices);
  const Landmarks marks = landmarks(g);
  EXPECT_FALSE(marks.has_toe);
  EXPECT_EQ(marks.crest.y(), 8.0);  // the highest vertex
}

}  // namespace
}  // namespace slopesph
