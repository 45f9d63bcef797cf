// Property sweep of the model's extent (solver/domain.h) over slopes whose widths, heights and
// face runs are not multiples of the spacing: the lattice, the base and the walls cover the same
// columns, the side-fixed particles are the outermost columns, the soil fills the outline to within
// the lattice's resolution, and the domain guard sees nothing until a particle is moved out.
// Construction only, no time stepping.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "solver/domain.h"
#include "solver/domain_guard.h"
#include "solver/particles.h"

namespace slopesph {
namespace {

struct Case {
  double angle_deg, height, crest, toe, foundation, dp;  // deg, m
  std::string name() const {
    std::ostringstream s;
    s << angle_deg << " deg, H " << height << " m, crest " << crest << " m, toe " << toe
      << " m, foundation " << foundation << " m, dp " << dp << " m";
    return s.str();
  }
};

Scenario scenario(const Case& c) {
  Scenario s;
  s.geometry.slope = {c.height, degrees_to_radians(c.angle_deg), c.crest, c.toe, c.foundation};
  s.discretization.particle_spacing = c.dp;
  return s;
}

std::vector<Case> sweep() {
  std::vector<Case> cases;
  const double angles[] = {20.0, 27.3, 40.0, 45.0, 53.7, 70.0};
  const double spacings[] = {0.7, 1.0, 1.3, 2.0, 2.5};
  // {height, crest, toe, foundation}: the seed's, then none of them multiples of the spacings.
  const double shapes[][4] = {
      {40.0, 30.0, 30.0, 10.0}, {13.3, 31.0, 9.9, 7.3}, {27.7, 17.3, 21.1, 3.1}};
  for (double a : angles)
    for (double dp : spacings)
      for (const auto& g : shapes) cases.push_back({a, g[0], g[1], g[2], g[3], dp});
  return cases;
}

// Every x, y here is an origin plus (k + 1/2) dp or a sum of n dp: equal to round-off.
double round_off(double dp) { return 1e-9 * dp; }

void check_columns(const Particles& p, const ModelDomain& d, int layers, const Case& c) {
  std::set<double> soil;
  for (std::size_t i = 0; i < p.soil; ++i) soil.insert(p.position[i].x());
  std::map<double, int> base;
  for (std::size_t i = p.soil; i < p.real; ++i) ++base[p.position[i].x()];
  // Soil and base x values come from one formula (Lattice::column_x): compared exactly.
  std::set<double> base_x;
  for (const auto& [x, rows] : base) {
    base_x.insert(x);
    EXPECT_EQ(rows, layers) << c.name() << ", base column " << x;
  }
  EXPECT_EQ(base_x, soil) << c.name();
  ASSERT_FALSE(soil.empty()) << c.name();
  EXPECT_NEAR(*soil.begin() - d.walls.left, 0.5 * c.dp, round_off(c.dp)) << c.name();
  EXPECT_NEAR(d.walls.right - *soil.rbegin(), 0.5 * c.dp, round_off(c.dp)) << c.name();
  for (std::size_t i = 0; i < p.soil; ++i) {
    const double x = p.position[i].x();
    const bool outer = x == *soil.begin() || x == *soil.rbegin();
    EXPECT_EQ(p.side_fixed[i], outer ? 1 : 0) << c.name() << ", particle " << i;
  }
}

void check_cover(const Particles& p, const ModelDomain& d, const Scenario& s, const Case& c) {
  const Polygon outline = soil_polygon(s.geometry);
  const BoundingBox box = bounding_box(outline);
  // A column is kept when its centre lies inside the box: walls within dp/2 of the outline.
  EXPECT_LE(std::abs(d.walls.left - box.min.x()), 0.5 * c.dp + round_off(c.dp)) << c.name();
  EXPECT_LE(std::abs(d.walls.right - box.max.x()), 0.5 * c.dp + round_off(c.dp)) << c.name();
  EXPECT_EQ(d.base_top_y, box.min.y()) << c.name();
  double top = -1.0;
  for (std::size_t i = 0; i < p.soil; ++i) {
    const Vec2& x = p.position[i];
    // Centres dp/2 inside every boundary (to round-off), so inside the walls and above the base.
    EXPECT_GE(x.x() - d.walls.left, 0.5 * c.dp - round_off(c.dp)) << c.name() << ", " << i;
    EXPECT_GE(d.walls.right - x.x(), 0.5 * c.dp - round_off(c.dp)) << c.name() << ", " << i;
    EXPECT_GE(x.y() - d.base_top_y, 0.5 * c.dp - round_off(c.dp)) << c.name() << ", " << i;
    top = std::max(top, x.y());
  }
  // The top row's cells end within dp/2 of the crest: the row whose centre is inside is kept.
  EXPECT_LE(std::abs(top + 0.5 * c.dp - box.max.y()), 0.5 * c.dp + round_off(c.dp)) << c.name();
  // Area: per column the count rounds the outline's height at the centre to whole cells (dp^2/2
  // per column, W/dp + 1 of them), the last column reaches up to dp/2 past or short of the right
  // edge over the full height, and the two columns where the top bends at the toe and the crest
  // add tan(angle) dp^2 / 8 each (under dp^2 together up to 70 deg): half a row strip plus half a
  // column strip plus one cell.
  const double width = box.max.x() - box.min.x(), height = box.max.y() - box.min.y();
  const double tolerance = 0.5 * c.dp * (width + c.dp + height) + c.dp * c.dp;
  const double soil_area = static_cast<double>(p.soil) * c.dp * c.dp;
  EXPECT_LE(std::abs(soil_area - signed_area(outline)), tolerance) << c.name();
}

// The guard: nothing on the lattice; a particle moved 0.51 dp past a boundary (past its 0.5 dp
// tolerance) is named, with its side, and the lowest index wins.
void check_guard(Particles p, const ModelDomain& d, const Case& c) {
  EXPECT_EQ(find_particle_outside(p, d, 2).particle, -1) << c.name();
  const double past = 0.51 * c.dp;
  const std::size_t a = p.soil / 3, b = p.soil / 2, e = p.soil - 1;
  p.position[e].y() = d.base_top_y - past;
  p.position[b].x() = d.walls.right + past;
  DomainExit exit = find_particle_outside(p, d, 3);
  EXPECT_EQ(exit.particle, static_cast<long>(b)) << c.name();
  EXPECT_EQ(exit.side, ExitSide::right_wall) << c.name();
  p.position[a].x() = d.walls.left - past;
  exit = find_particle_outside(p, d, 1);
  EXPECT_EQ(exit.particle, static_cast<long>(a)) << c.name();
  EXPECT_EQ(exit.side, ExitSide::left_wall) << c.name();
  p.position[a].x() = d.walls.left + 0.5 * c.dp;
  p.position[b].x() = d.walls.right - 0.5 * c.dp;
  exit = find_particle_outside(p, d, 4);
  EXPECT_EQ(exit.particle, static_cast<long>(e)) << c.name();
  EXPECT_EQ(exit.side, ExitSide::below_base) << c.name();
}

TEST(DomainSweep, LatticeBaseAndWallsCoverTheSameColumns) {
  int checked = 0;
  for (const Case& c : sweep()) {
    const Scenario s = scenario(c);
    const Particles p = build_particles(s);
    const ModelDomain d = model_domain(s);
    check_columns(p, d, s.discretization.boundary_layers, c);
    check_cover(p, d, s, c);
    check_guard(p, d, c);
    ++checked;
  }
  EXPECT_EQ(checked, 6 * 5 * 3);
}

}  // namespace
}  // namespace slopesph
