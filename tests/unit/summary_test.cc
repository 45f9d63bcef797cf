// The engineering summary of synthetic end states of the default slope at 2 m spacing: crest
// displacement, largest displacement, displaced area, run-out past the toe, and whether a band of
// plastic shear forms a slip surface across the slope, where it runs, and how close to a wall.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "solver/geometry.h"
#include "solver/particles.h"
#include "solver/summary_builder.h"
#include "solver/trust.h"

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
  EXPECT_TRUE(s.slip_surface.empty());
  EXPECT_TRUE(std::isnan(s.slip_surface_wall_clearance));
  EXPECT_TRUE(std::isnan(s.slip_surface_exits[0].x()) && std::isnan(s.slip_surface_exits[1].y()));
  EXPECT_EQ(s.failed_particles, 0);
  EXPECT_EQ(s.sheared_1pct.particles, 0);
  EXPECT_EQ(s.sheared_10pct.area, 0.0);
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
  EXPECT_EQ(s.crest_point, m.start[crest]);  // the summary says which point it read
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

TEST(Summary, ShearedSoilIsCountedAboveEachStrain) {
  // Strains at and just above the two thresholds: "above" is strict, as for displaced_area.
  Model m = default_slope();
  const double strains[] = {0.5 * kShearedStrainLow,
                            kShearedStrainLow,
                            1.01 * kShearedStrainLow,
                            0.05,
                            kShearedStrainHigh,
                            1.01 * kShearedStrainHigh,
                            0.5,
                            2.0};
  for (std::size_t k = 0; k < std::size(strains); ++k)
    m.particles.plastic_strain[10 * k] = strains[k];
  const Summary s = summarize(m);
  EXPECT_EQ(s.sheared_1pct.particles, 6);   // 1.01 %, 5 %, 10 %, 10.1 %, 50 %, 200 %
  EXPECT_EQ(s.sheared_10pct.particles, 3);  // 10.1 %, 50 %, 200 %
  EXPECT_EQ(s.sheared_1pct.area, 6 * 4.0);  // m^2, 2 m x 2 m each
  EXPECT_EQ(s.sheared_10pct.area, 3 * 4.0);
  EXPECT_EQ(s.max_plastic_strain, 2.0);
  EXPECT_EQ(s.failed_particles, 0);  // the flag, not the strain: none set here
}

// Plastic strain `value` on particles within a spacing of the circle about `centre`, optionally
// only below `max_y` or inside [x_low, x_high].
void shear_band(Model& m, double value, double max_y = INFINITY, double x_low = -INFINITY,
                double x_high = INFINITY, const Vec2& centre = kCentre) {
  for (std::size_t i = 0; i < m.particles.soil; ++i) {
    const Vec2& x = m.start[i];
    const bool on_arc = std::abs((x - centre).norm() - kRadius) <= 2.0;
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

namespace slopesph {
namespace {

double off_arc(const Vec2& x, const Vec2& centre = kCentre) {
  return std::abs((x - centre).norm() - kRadius);  // m
}

bool warns(const std::vector<Warning>& warnings, const std::string& code) {
  return std::any_of(warnings.begin(), warnings.end(),
                     [&](const Warning& w) { return w.code == code; });
}

TEST(SlipSurface, FollowsTheArcFromExitToExit) {
  Model m = default_slope();
  shear_band(m, 0.2);
  const Summary s = summarize(m);
  const double dp = 2.0;
  const std::vector<Vec2>& line = s.slip_surface;
  ASSERT_GE(line.size(), 20u);  // an arc of about 82 m in slices of 3 m
  for (const Vec2& x : line) EXPECT_LE(off_arc(x), 0.5 * dp) << x.transpose();
  // From exit to exit without a gap, in order along the arc (the angle about the centre grows
  // from the toe to the crest), the steep back scarp under the crest included.
  for (std::size_t k = 1; k < line.size(); ++k) {
    EXPECT_LE((line[k] - line[k - 1]).norm(), 2.0 * dp) << k;
    const Vec2 a = line[k - 1] - kCentre, b = line[k] - kCentre;
    EXPECT_GT(a.x() * b.y() - a.y() * b.x(), 0.0) << k;
  }
  // The arc meets the face at (30.17, 10.17) m, just above the toe, and the crest at (87.5, 50) m;
  // the exits lie on the outline.
  EXPECT_LE((line.front() - Vec2(30.17, 10.17)).norm(), dp) << line.front().transpose();
  EXPECT_LE((line.back() - Vec2(87.5, 50.0)).norm(), dp) << line.back().transpose();
  EXPECT_NEAR(line.front().y() - line.front().x(), -20.0, 1e-9);  // the face, y = x - 20
  EXPECT_EQ(line.back().y(), 50.0);                               // the crest platform
  EXPECT_EQ(s.slip_surface_exits[0], line.front());
  EXPECT_EQ(s.slip_surface_exits[1], line.back());
  // Nearest a wall at the crest exit: 100 m - 87.5 m; no warning.
  EXPECT_EQ(s.slip_surface_wall_clearance, 100.0 - line.back().x());
  EXPECT_NEAR(s.slip_surface_wall_clearance, 12.5, dp);
  EXPECT_FALSE(warns(trust_warnings(s, m.scenario, m.particles.soil), "slip_surface_at_wall"));
}

TEST(SlipSurface, NoneWithoutASlipSurface) {
  Model m = default_slope();
  shear_band(m, 0.2, 8.0);  // buried
  const Summary s = summarize(m);
  EXPECT_TRUE(s.slip_surface.empty());
  EXPECT_TRUE(std::isnan(s.slip_surface_wall_clearance));
  EXPECT_FALSE(warns(trust_warnings(s, m.scenario, m.particles.soil), "slip_surface_at_wall"));
}

TEST(SlipSurface, ABandIntoTheSideWallWarns) {
  // The critical circle moved 12.5 m toward the crest: it leaves the crest at the right wall
  // (x = 100 m), running up the last column, which is no free surface, into the wall.
  Model m = default_slope();
  const Vec2 centre = kCentre + Vec2(12.5, 0.0);
  shear_band(m, 0.2, INFINITY, -INFINITY, INFINITY, centre);
  const Summary s = summarize(m);
  ASSERT_TRUE(s.slip_surface_formed);
  for (const Vec2& x : s.slip_surface) EXPECT_LE(off_arc(x, centre), 2.0) << x.transpose();
  EXPECT_EQ(s.slip_surface.back().x(), 100.0);  // the exit is on the wall
  EXPECT_EQ(s.slip_surface_wall_clearance, 0.0);
  const std::vector<Warning> warnings = trust_warnings(s, m.scenario, m.particles.soil);
  ASSERT_TRUE(warns(warnings, "slip_surface_at_wall"));
  const std::string& message = warnings.back().message;
  EXPECT_NE(message.find("right side wall"), std::string::npos) << message;
  EXPECT_NE(message.find("crest_width_m"), std::string::npos) << message;
}

TEST(SlipSurface, WarnsBelowTwoSpacingsFromAWall) {
  // Hand-made slip surfaces on the default slope (walls at 0 and 100 m, dp = 2 m), either side of
  // 2 dp = 4 m from the left wall, then near both walls.
  Scenario scenario;
  scenario.discretization.particle_spacing = 2.0;
  const auto warnings_for = [&](const std::vector<Vec2>& line) {
    Summary s;
    s.slip_surface = line;
    s.slip_surface_wall_clearance = wall_clearance(line, model_domain(scenario).walls);
    return trust_warnings(s, scenario, 100);
  };
  EXPECT_FALSE(
      warns(warnings_for({{4.0, 10.0}, {50.0, 5.0}, {87.5, 50.0}}), "slip_surface_at_wall"));
  const std::vector<Warning> left = warnings_for({{3.9, 10.0}, {50.0, 5.0}, {87.5, 50.0}});
  ASSERT_TRUE(warns(left, "slip_surface_at_wall"));
  EXPECT_NE(left.back().message.find("within 3.9 m (1.9 particle spacings) of the left side wall"),
            std::string::npos)
      << left.back().message;
  EXPECT_NE(left.back().message.find("toe_width_m"), std::string::npos);
  EXPECT_EQ(left.back().message.find("crest_width_m"), std::string::npos);
  const std::vector<Warning> both = warnings_for({{1.0, 10.0}, {50.0, 5.0}, {100.0, 43.0}});
  ASSERT_TRUE(warns(both, "slip_surface_at_wall"));
  const std::string& message = both.back().message;
  EXPECT_NE(message.find("within 1 m (0.5 particle spacings) of the left side wall"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("runs into the right side wall at x = 100 m"), std::string::npos);
  EXPECT_NE(message.find("toe_width_m"), std::string::npos);
  EXPECT_NE(message.find("crest_width_m"), std::string::npos);
}

TEST(SlipSurface, ABandIntoASideWhoseLevelGroundFailedWarnsOfThatFailureInstead) {
  // Free-field sides (the default slope, walls at 0 and 100 m, dp = 2 m): the band runs into the
  // right side, whose free-field column failed from y = 12 to 36 m; the left side stays elastic.
  Scenario scenario;
  scenario.discretization.particle_spacing = 2.0;
  scenario.discretization.side_boundary = SideBoundary::free_field;
  Summary s;
  s.slip_surface = {{30.0, 10.0}, {60.0, 8.0}, {100.0, 20.0}};
  s.slip_surface_wall_clearance = wall_clearance(s.slip_surface, model_domain(scenario).walls);
  s.free_field_failure[1] = {12.0, 36.0};
  std::vector<Warning> warnings = trust_warnings(s, scenario, 100);
  // The band runs on into ground that fails: not a wall's doing, so no slip_surface_at_wall.
  EXPECT_FALSE(warns(warnings, "slip_surface_at_wall"));
  ASSERT_TRUE(warns(warnings, "free_field_failed"));
  const auto failed = std::find_if(warnings.begin(), warnings.end(),
                                   [](const Warning& w) { return w.code == "free_field_failed"; });
  EXPECT_NE(failed->message.find("the right one from y = 12 to 36 m"), std::string::npos)
      << failed->message;
  EXPECT_EQ(failed->message.find("left one"), std::string::npos) << failed->message;
  // The same band near the left side too, whose ground stood: that side still warns, alone.
  s.slip_surface.front() = {1.0, 10.0};
  s.slip_surface_wall_clearance = wall_clearance(s.slip_surface, model_domain(scenario).walls);
  warnings = trust_warnings(s, scenario, 100);
  ASSERT_TRUE(warns(warnings, "slip_surface_at_wall"));
  const auto at_wall = std::find_if(warnings.begin(), warnings.end(), [](const Warning& w) {
    return w.code == "slip_surface_at_wall";
  });
  EXPECT_NE(at_wall->message.find("left side wall"), std::string::npos) << at_wall->message;
  EXPECT_EQ(at_wall->message.find("right side wall"), std::string::npos) << at_wall->message;
  // Level ground that stood: no such warning.
  s.free_field_failure[1] = HeightRange{};
  EXPECT_FALSE(warns(trust_warnings(s, scenario, 100), "free_field_failed"));
}

TEST(SlipSurface, BesideRollersAFailedColumnSaysTheGroundWouldFailAndTheWallStillWarns) {
  // The same band beside roller walls, whose watched column failed: the wall does bound the
  // model's ground, so slip_surface_at_wall stays, and free_field_failed says what would happen.
  Scenario scenario;
  scenario.discretization.particle_spacing = 2.0;
  Summary s;
  s.slip_surface = {{30.0, 10.0}, {60.0, 8.0}, {100.0, 20.0}};
  s.slip_surface_wall_clearance = wall_clearance(s.slip_surface, model_domain(scenario).walls);
  s.free_field_failure[1] = {-1.0, 18.6};
  const std::vector<Warning> warnings = trust_warnings(s, scenario, 100);
  EXPECT_TRUE(warns(warnings, "slip_surface_at_wall"));
  ASSERT_TRUE(warns(warnings, "free_field_failed"));
  const auto failed = std::find_if(warnings.begin(), warnings.end(),
                                   [](const Warning& w) { return w.code == "free_field_failed"; });
  EXPECT_NE(failed->message.find("would fail"), std::string::npos) << failed->message;
  EXPECT_NE(failed->message.find("the right one from y = -1 to 18.6 m"), std::string::npos)
      << failed->message;
  EXPECT_NE(failed->message.find("\"free_field\""), std::string::npos) << failed->message;
}

TEST(SlipSurface, WallClearanceIsTheNearestVertexToEitherWall) {
  const SideWalls walls{0.0, 100.0};
  EXPECT_EQ(wall_clearance({{30.0, 10.0}, {50.0, 2.0}, {96.5, 50.0}}, walls), 3.5);
  EXPECT_EQ(wall_clearance({{2.5, 10.0}, {50.0, 2.0}, {96.5, 50.0}}, walls), 2.5);
  EXPECT_EQ(wall_clearance({{-0.3, 10.0}, {50.0, 2.0}}, walls), 0.0);  // past a wall: 0
  EXPECT_TRUE(std::isnan(wall_clearance({}, walls)));
}

TEST(PorePressureWarning, AWaterTableUnderShakingWarnsThatThePorePressuresStayDrained) {
  // The pore pressures are a given drained field (solver/pore_pressure.h): under shaking nothing
  // raises them, which a loose saturated soil would do.
  Scenario scenario;
  const Summary s;
  EXPECT_FALSE(warns(trust_warnings(s, scenario, 100), "pore_pressure_drained"));  // dry
  scenario.water_table.vertices = {{0.0, 5.0}, {100.0, 20.0}};
  const std::vector<Warning> wet = trust_warnings(s, scenario, 100);
  ASSERT_TRUE(warns(wet, "pore_pressure_drained"));
  EXPECT_NE(wet.back().message.find("underestimated"), std::string::npos) << wet.back().message;
  // No shaking, no warning: a water table at rest, a motion of no amplitude, a record of zeros.
  Scenario at_rest = scenario;
  at_rest.ground_motion.type = GroundMotion::Type::none;
  EXPECT_FALSE(warns(trust_warnings(s, at_rest, 100), "pore_pressure_drained"));
  at_rest = scenario;
  at_rest.ground_motion.amplitude = 0.0;
  EXPECT_FALSE(warns(trust_warnings(s, at_rest, 100), "pore_pressure_drained"));
  at_rest.ground_motion.type = GroundMotion::Type::record;
  at_rest.ground_motion.acceleration = {0.0, 0.0, 0.0};
  EXPECT_FALSE(warns(trust_warnings(s, at_rest, 100), "pore_pressure_drained"));
  at_rest.ground_motion.acceleration = {0.0, 0.5, 0.0};  // a record that moves warns
  EXPECT_TRUE(warns(trust_warnings(s, at_rest, 100), "pore_pressure_drained"));
}

}  // namespace
}  // namespace slopesph
