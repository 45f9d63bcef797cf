// The engineering summary of synthetic end states of the default slope at 2 m spacing: crest
// displacement, largest displacement, displaced area, run-out past the toe, and whether a band of
// plastic shear forms a slip surface across the slope.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "solver/geometry.h"
#include "solver/particles.h"
#include "solver/summary_builder.h"

namespace slopesph {
namespace {

struct Model {
  Scenario scenario;
  Particles particles;
  std::vector<Vec2> start;  // soil positions at the start of shaking
};

Model default_slope() {
  Model m;
  m.scenario.discretization.particle_spacing = 2.0;
  m.particles = build_particles(m.scenario);
  m.start.assign(m.particles.position.begin(),
                 m.particles.position.begin() + static_cast<long>(m.particles.soil));
  return m;
}

void displace(Model& m, std::size_t i, const Vec2& u) {
  m.particles.displacement[i] = u;
  m.particles.position[i] = m.start[i] + u;
}

Summary summarize(const Model& m) { return summarize(m.particles, m.scenario, m.start, 2.4); }

// Critical circle of the default slope by Bishop's method (validation.md section 9): centre
// (45, 50) m, radius 42.5 m; it leaves the toe platform near x = 30.6 m and the crest at 87.5 m.
const Vec2 kCentre(45.0, 50.0);
constexpr double kRadius = 42.5;

TEST(Summary, UndisturbedSlope) {
  const Model m = default_slope();
  const Summary s = summarize(m);
  EXPECT_EQ(s.max_displacement, 0.0);
  EXPECT_EQ(s.displaced_area, 0.0);
  EXPECT_EQ(s.runout_distance, 0.0);
  EXPECT_EQ(s.crest_displacement, 0.0);
  EXPECT_FALSE(s.slip_surface_formed);
  EXPECT_EQ(s.failed_particles, 0);
  EXPECT_EQ(s.displacement_threshold, m.scenario.output.displacement_threshold);
}

TEST(Summary, SlidingMassAboveTheCriticalCircle) {
  // Soil above the circle slides down the face by u; one particle near the toe runs out 7 m.
  Model m = default_slope();
  const Vec2 u(-0.6, -0.35);  // m
  long sliding = 0;
  std::size_t runner =
      m.particles.soil;  // the sliding particle above the toe level nearest the toe
  for (std::size_t i = 0; i < m.particles.soil; ++i) {
    if ((m.start[i] - kCentre).norm() >= kRadius) continue;
    displace(m, i, u);
    ++sliding;
    const bool nearer = runner == m.particles.soil || m.start[i].x() < m.start[runner].x();
    if (m.start[i].y() > 10.0 && nearer) runner = i;
  }
  ASSERT_GT(sliding, 50);
  ASSERT_LT(runner, m.particles.soil);
  const Vec2 toe(30.0, 10.0);
  displace(m, runner, Vec2(toe.x() - 7.0, m.start[runner].y() - 1.0) - m.start[runner]);
  const Summary s = summarize(m);

  const double dp = 2.0;
  EXPECT_NEAR(s.displaced_area, static_cast<double>(sliding) * dp * dp, 1e-9);  // m^2
  EXPECT_NEAR(s.runout_distance, 7.0, 1e-6);  // m; the toe landmark carries 3e-8 m
  EXPECT_NEAR(s.max_displacement, m.particles.displacement[runner].norm(), 0.0);
  // The crest monitor is the soil particle that started nearest to the crest edge (70, 50); it
  // lies inside the circle and slid by u.
  std::size_t crest = 0;
  for (std::size_t i = 0; i < m.particles.soil; ++i)
    if ((m.start[i] - Vec2(70, 50)).norm() < (m.start[crest] - Vec2(70, 50)).norm()) crest = i;
  ASSERT_LT((m.start[crest] - kCentre).norm(), kRadius);
  EXPECT_EQ(s.crest_displacement_x, u.x());
  EXPECT_EQ(s.crest_displacement_y, u.y());
  EXPECT_NEAR(s.crest_displacement, u.norm(), 1e-15);
}

TEST(Summary, DisplacementAtTheThresholdIsNotCounted) {
  Model m = default_slope();
  const double threshold = m.scenario.output.displacement_threshold;
  displace(m, 10, Vec2(threshold, 0.0));          // |u| = threshold: not above it
  displace(m, 11, Vec2(0.0, -1.01 * threshold));  // above
  const Summary s = summarize(m);
  EXPECT_NEAR(s.displaced_area, 4.0, 1e-12);  // one 2 m x 2 m cell
  EXPECT_EQ(s.runout_distance, 0.0);          // foundation particles never count as run-out
}

// Plastic strain `value` on particles within a spacing of the circle, optionally only below
// `max_y` or inside [x_low, x_high].
void shear_band(Model& m, double value, double max_y = INFINITY, double x_low = -INFINITY,
                double x_high = INFINITY) {
  for (std::size_t i = 0; i < m.particles.soil; ++i) {
    const Vec2& x = m.start[i];
    const bool on_arc = std::abs((x - kCentre).norm() - kRadius) <= 2.0;
    if (on_arc && x.y() < max_y && x.x() >= x_low && x.x() <= x_high) {
      m.particles.plastic_strain[i] = value;
      m.particles.failed[i] = 1;
    }
  }
}

TEST(Summary, SlipSurfaceAcrossTheSlope) {
  Model m = default_slope();
  shear_band(m, 0.2);
  const Summary s = summarize(m);
  EXPECT_TRUE(s.slip_surface_formed);
  EXPECT_EQ(s.max_plastic_strain, 0.2);
  EXPECT_GT(s.failed_particles, 30);
}

TEST(Summary, NoSlipSurfaceWhenTheBandIsBuried) {
  // The deep part of the circle only (below the toe platform, y < 8 m): it never reaches the
  // free surface.
  Model m = default_slope();
  shear_band(m, 0.2, 8.0);
  EXPECT_FALSE(summarize(m).slip_surface_formed);
}

TEST(Summary, NoSlipSurfaceWhenTheBandIsShort) {
  // Only near the toe (x in [25, 40] m): it reaches the surface, but over much less than a
  // quarter of the model width (25 m).
  Model m = default_slope();
  shear_band(m, 0.2, INFINITY, 25.0, 40.0);
  EXPECT_FALSE(summarize(m).slip_surface_formed);
}

TEST(Summary, NoSlipSurfaceBelowTheShearBandStrain) {
  Model m = default_slope();
  shear_band(m, 0.9 * kShearBandStrain);
  EXPECT_FALSE(summarize(m).slip_surface_formed);
}

TEST(Summary, BrokenBandIsNotASlipSurface) {
  // The full circle with a 10 m gap in the middle of the face: two bands, each reaching the
  // surface at one end only, neither spanning the slope.
  Model m = default_slope();
  shear_band(m, 0.2);
  for (std::size_t i = 0; i < m.particles.soil; ++i)
    if (m.start[i].x() > 50.0 && m.start[i].x() < 60.0) m.particles.plastic_strain[i] = 0.0;
  EXPECT_FALSE(summarize(m).slip_surface_formed);
}

}  // namespace
}  // namespace slopesph
