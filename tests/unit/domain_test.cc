// The extent of the model (solver/domain.h): walls at the outer edges of the lattice's outermost
// columns, the base under exactly those columns, the side-fixed particles on them; and the guard
// that names the first soil particle outside (solver/domain_guard.h).
#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "solver/domain.h"
#include "solver/domain_guard.h"
#include "solver/particles.h"
#include "solver/simulation.h"

namespace slopesph {
namespace {

// Walls are sums of a corner and n dp, column centres of (i + 1/2) dp: the two agree to round-off,
// far below a millimetre.
constexpr double kRoundOff = 1e-9;  // m

Scenario slope(double angle_deg, double crest_width, double dp) {
  Scenario s;
  s.geometry.slope.face_angle = degrees_to_radians(angle_deg);
  s.geometry.slope.crest_width = crest_width;
  s.discretization.particle_spacing = dp;
  return s;
}

std::set<double> soil_columns(const Particles& p) {
  std::set<double> x;
  for (std::size_t i = 0; i < p.soil; ++i) x.insert(p.position[i].x());
  return x;
}

TEST(Domain, FortyDegreeSlopeAtTwoMetresReachesTheRightEdge) {
  // The user's case: toe 30 + face 40 / tan 40 deg = 47.67 + crest 30 = 107.67 m. The column
  // centred at 107 m lies inside, so the lattice has 54 columns and the right wall stands at 108 m,
  // 0.33 m past the outline (the old lattice stopped at 105 m with the wall at 107.67 m).
  const Scenario s = slope(40.0, 30.0, 2.0);
  const ModelDomain d = model_domain(s);
  EXPECT_NEAR(d.walls.left, 0.0, kRoundOff);
  EXPECT_NEAR(d.walls.right, 108.0, kRoundOff);
  EXPECT_EQ(d.base_top_y, 0.0);
  const Particles p = build_particles(s);
  const std::set<double> columns = soil_columns(p);
  EXPECT_EQ(columns.size(), 54u);
  EXPECT_NEAR(*columns.rbegin(), 107.0, kRoundOff);
  EXPECT_EQ(p.real - p.soil, 3u * 54u);  // three base rows under every column
}

TEST(Domain, CentreOnTheRightEdgeIsOutside) {
  // Crest 31 m at 45 deg: 101 m wide, and the centre of a 51st column would lie on the right edge
  // (to round-off): the lattice keeps 50 columns and the wall stands at 100 m, dp/2 inside the
  // outline. The old rule put the wall at 101 m and, with the last centre 2 m from it, fixed no
  // particle on the right side.
  const Scenario s = slope(45.0, 31.0, 2.0);
  const ModelDomain d = model_domain(s);
  EXPECT_NEAR(d.walls.right, 100.0, kRoundOff);
  const Particles p = build_particles(s);
  EXPECT_NEAR(*soil_columns(p).rbegin(), 99.0, kRoundOff);
  int right = 0;
  for (std::size_t i = 0; i < p.soil; ++i) right += p.side_fixed[i] && p.position[i].x() > 50.0;
  EXPECT_EQ(right, 25);  // the crest column: 50 m high, 25 rows of 2 m
}

TEST(Domain, LatticeKeepsTheTopRowWhoseCentreIsInside) {
  // A 4 m x 5.8 m block at 1 m: the sixth row's centres (y = 5.5 m) are inside, so the lattice has
  // six rows (the old floor(5.8) kept five and lost a 0.8 m strip).
  const Polygon block = {{0, 0}, {4, 0}, {4, 5.8}, {0, 5.8}};
  EXPECT_EQ(fill_lattice(block, 1.0).size(), 24u);
  const Lattice lattice = polygon_lattice(block, 1.0);
  EXPECT_EQ(lattice.rows, 6);
  EXPECT_EQ(lattice.columns, 4);
}

TEST(Domain, WallsAndBaseShareTheLatticeColumns) {
  // A general polygon 6.3 m wide at 0.5 m: 13 columns (the 13th centred at 6.25 m), walls at 0
  // and 6.5 m; base columns are the soil's x values bit for bit (one formula, column_x).
  Scenario s;
  s.geometry.type = Geometry::Type::polygon;
  s.geometry.vertices = {{0, 0}, {6.3, 0}, {6.3, 2.2}, {0, 1.1}};
  s.discretization.particle_spacing = 0.5;
  const ModelDomain d = model_domain(s);
  EXPECT_NEAR(d.walls.right, 6.5, kRoundOff);
  const Particles p = build_particles(s);
  std::set<double> base;
  for (std::size_t i = p.soil; i < p.real; ++i) base.insert(p.position[i].x());
  EXPECT_EQ(base, soil_columns(p));
  EXPECT_EQ(base.size(), 13u);
}

TEST(Domain, SideFixedParticlesAreTheOutermostColumns) {
  const Scenario s = slope(40.0, 30.0, 2.0);
  const Particles p = build_particles(s);
  const std::set<double> columns = soil_columns(p);
  for (std::size_t i = 0; i < p.soil; ++i) {
    const double x = p.position[i].x();
    const bool outer = x == *columns.begin() || x == *columns.rbegin();  // same formula: exact
    EXPECT_EQ(p.side_fixed[i], outer ? 1 : 0) << "particle " << i;
  }
  Scenario periodic = s;
  periodic.discretization.side_boundary = SideBoundary::periodic;
  const Particles q = build_particles(periodic);
  EXPECT_EQ(std::count(q.side_fixed.begin(), q.side_fixed.end(), 1), 0);  // nothing is held
}

// The guard on a 4 m x 3 m block at 0.5 m (walls at 0 and 4 m, base top at 0, 48 soil particles).
class DomainGuard : public ::testing::Test {
 protected:
  void SetUp() override {
    s_.geometry.type = Geometry::Type::polygon;
    s_.geometry.vertices = {{0, 0}, {4, 0}, {4, 3}, {0, 3}};
    s_.discretization.particle_spacing = kDp;
    p_ = build_particles(s_);
    d_ = model_domain(s_);
  }
  static constexpr double kDp = 0.5;  // m
  Scenario s_;
  Particles p_;
  ModelDomain d_{};
};

TEST_F(DomainGuard, FindsNothingOnTheLattice) {
  EXPECT_EQ(find_particle_outside(p_, d_, 1).particle, -1);
  EXPECT_NO_THROW(check_particles_inside(p_, d_, 1, 0.0, 1));
}

TEST_F(DomainGuard, ToleratesHalfASpacingPastABoundary) {
  // 0.49 dp past is settlement against the boundary; 0.51 dp past has gone through it.
  p_.position[5].y() = -0.49 * kDp;
  p_.position[6].x() = 4.0 + 0.49 * kDp;
  p_.position[7].x() = -0.49 * kDp;
  EXPECT_EQ(find_particle_outside(p_, d_, 1).side, ExitSide::inside);
  p_.position[7].x() = -0.51 * kDp;
  const DomainExit exit = find_particle_outside(p_, d_, 1);
  EXPECT_EQ(exit.particle, 7);
  EXPECT_EQ(exit.side, ExitSide::left_wall);
}

TEST_F(DomainGuard, NamesTheLowestIndexWhateverTheThreads) {
  p_.position[40] = {2.0, -1.0};
  p_.position[30] = {4.6, 1.0};
  p_.position[45] = {-0.4, 1.0};
  for (int threads : {1, 2, 3, 7}) {
    const DomainExit exit = find_particle_outside(p_, d_, threads);
    EXPECT_EQ(exit.particle, 30) << threads << " threads";
    EXPECT_EQ(exit.side, ExitSide::right_wall) << threads << " threads";
    EXPECT_EQ(exit.position, Vec2(4.6, 1.0));
  }
}

TEST_F(DomainGuard, IgnoresBaseParticlesAndNaN) {
  // Base particles sit below the base's top by construction; NaN is the stability guard's.
  p_.position[0] = {std::numeric_limits<double>::quiet_NaN(), 0.25};
  EXPECT_EQ(find_particle_outside(p_, d_, 2).particle, -1);
}

TEST_F(DomainGuard, ThrowsParticleLeftDomainWithWhereAndWhen) {
  p_.position[12] = {1.25, -0.4};
  try {
    check_particles_inside(p_, d_, 17, 3.2, 2);
    FAIL() << "no ParticleLeftDomain";
  } catch (const ParticleLeftDomain& e) {
    EXPECT_EQ(e.step, 17);
    EXPECT_EQ(e.time, 3.2);
    EXPECT_EQ(e.particle, 12);
    EXPECT_STREQ(e.what(),
                 "particle 12 left the domain at (1.25, -0.4) m at t = 3.2 s (below the rigid base "
                 "at y = 0 m)");
  }
}

TEST(DomainMessage, NamesTheWall) {
  const ModelDomain d{{0.0, 105.0}, 0.0, 2.0};
  EXPECT_EQ(describe_exit({51, {106.8, 3.0}, ExitSide::right_wall}, d, 3.2),
            "particle 51 left the domain at (106.8, 3) m at t = 3.2 s (beyond the right wall at "
            "x = 105 m)");
  EXPECT_EQ(
      describe_exit({2, {-1.5, 3.0}, ExitSide::left_wall}, d, 0.5),
      "particle 2 left the domain at (-1.5, 3) m at t = 0.5 s (beyond the left wall at x = 0 m)");
}

TEST(DomainMessage, NamesAFreeFieldColumnAsSuch) {
  ModelDomain d{{0.0, 105.0}, 0.0, 2.0};
  d.sides = SideBoundary::free_field;
  EXPECT_EQ(describe_exit({51, {106.8, 3.0}, ExitSide::right_wall}, d, 3.2),
            "particle 51 left the domain at (106.8, 3) m at t = 3.2 s (beyond the right "
            "free-field column at x = 105 m)");
}

TEST_F(DomainGuard, APeriodicModelHasNoSideToLeaveBy) {
  // Past a seam is not outside (the step wraps it, wrap_into_period); below the base still is.
  d_.sides = SideBoundary::periodic;
  p_.position[7].x() = -0.9 * kDp;
  p_.position[30].x() = 4.0 + 0.9 * kDp;
  EXPECT_EQ(find_particle_outside(p_, d_, 1).particle, -1);
  p_.position[12] = {1.25, -0.4};
  EXPECT_EQ(find_particle_outside(p_, d_, 2).side, ExitSide::below_base);
}

TEST(Domain, WrapIntoPeriodKeepsXInTheHalfOpenPeriod) {
  const SideWalls walls{-1.0, 3.0};  // period 4 m
  for (const auto& [x, wrapped] : std::vector<std::pair<double, double>>{
           {3.25, -0.75}, {3.0, -1.0}, {-1.0, -1.0}, {-1.5, 2.5}, {0.5, 0.5}}) {
    Vec2 v(x, 7.0);
    wrap_into_period(v, walls);
    EXPECT_EQ(v, Vec2(wrapped, 7.0)) << "x = " << x;  // one add of the period: exact in binary
  }
  // Just left of the left seam, x + 4 rounds to 3 = the right seam: kept just inside it.
  Vec2 v(std::nextafter(-1.0, -2.0), 7.0);
  wrap_into_period(v, walls);
  EXPECT_LT(v.x(), walls.right);
  EXPECT_GE(v.x(), walls.left);
}

}  // namespace
}  // namespace slopesph

namespace slopesph {
namespace {

// The cost estimate counts what build_particles builds: the base under every lattice column,
// including the last one when the width is not a multiple of dp (40 deg at 2 m: 107.67 m).
TEST(Domain, EstimateCountsTheParticlesItWillBuild) {
  Scenario s;
  s.geometry.slope.face_angle = degrees_to_radians(40.0);
  s.discretization.particle_spacing = 2.0;
  const Particles p = build_particles(s);
  const Estimate e = estimate(s);
  EXPECT_EQ(e.soil_particles, static_cast<long>(p.soil));
  EXPECT_EQ(e.boundary_particles, static_cast<long>(p.real - p.soil));
}

}  // namespace
}  // namespace slopesph
