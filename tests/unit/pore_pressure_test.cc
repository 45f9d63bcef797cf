// The pore-pressure field of a water table (solver/pore_pressure.h).
#include <cmath>

#include <gtest/gtest.h>

#include "solver/pore_pressure.h"

namespace slopesph {
namespace {

WaterTable sloping_line(WaterTable::Head head) {
  WaterTable w;
  w.vertices = {{0.0, 10.0}, {10.0, 10.0}, {20.0, 15.0}};  // level, then rising 1 in 2
  w.water_density = 1000.0;
  w.head = head;
  return w;
}

TEST(PorePressure, LineIsLinearBetweenVerticesAndLevelBeyondItsEnds) {
  const WaterTable w = sloping_line(WaterTable::Head::hydrostatic);
  EXPECT_DOUBLE_EQ(phreatic_height(w, -5.0), 10.0);
  EXPECT_DOUBLE_EQ(phreatic_height(w, 5.0), 10.0);
  EXPECT_DOUBLE_EQ(phreatic_height(w, 15.0), 12.5);
  EXPECT_DOUBLE_EQ(phreatic_height(w, 20.0), 15.0);
  EXPECT_DOUBLE_EQ(phreatic_height(w, 30.0), 15.0);
  EXPECT_TRUE(std::isinf(phreatic_height(WaterTable{}, 3.0)));  // no line: -infinity
}

TEST(PorePressure, HydrostaticBelowTheLineZeroAbove) {
  const WaterTable w = sloping_line(WaterTable::Head::hydrostatic);
  const double g = 9.80665;
  EXPECT_DOUBLE_EQ(pore_pressure_at(w, g, Vec2(5.0, 4.0)), 1000.0 * g * 6.0);
  EXPECT_DOUBLE_EQ(pore_pressure_at(w, g, Vec2(15.0, 2.5)), 1000.0 * g * 10.0);
  EXPECT_EQ(pore_pressure_at(w, g, Vec2(15.0, 13.0)), 0.0);
  EXPECT_EQ(pore_pressure_at(WaterTable{}, g, Vec2(15.0, 0.0)), 0.0);
  EXPECT_EQ(pore_pressure_at(w, 0.0, Vec2(5.0, 4.0)), 0.0) << "ramps with gravity from zero";
}

TEST(PorePressure, ParallelSeepageScalesTheHeadByCosSquaredOfTheLine) {
  const WaterTable w = sloping_line(WaterTable::Head::parallel_seepage);
  const double cos2 = 1.0 / (1.0 + 0.25);  // slope 1 in 2
  EXPECT_DOUBLE_EQ(pressure_head(w, Vec2(15.0, 2.5)), 10.0 * cos2);
  EXPECT_DOUBLE_EQ(pressure_head(w, Vec2(5.0, 4.0)), 6.0) << "level segment: cos^2 = 1";
  EXPECT_DOUBLE_EQ(pressure_head(w, Vec2(25.0, 5.0)), 10.0) << "held level past the end";
}

TEST(PorePressure, SaturatedDensityBelowTheLineWhereAParticleStarts) {
  const WaterTable w = sloping_line(WaterTable::Head::hydrostatic);
  Material m;
  m.density = 1700.0;
  EXPECT_EQ(density_at_start(m, w, Vec2(5.0, 4.0)), 1700.0) << "absent: the density";
  m.saturated_density = 2000.0;
  EXPECT_EQ(density_at_start(m, w, Vec2(5.0, 4.0)), 2000.0);
  EXPECT_EQ(density_at_start(m, w, Vec2(5.0, 11.0)), 1700.0);
  EXPECT_EQ(density_at_start(m, WaterTable{}, Vec2(5.0, -100.0)), 1700.0);
}

TEST(PorePressure, GhostsTakeTheirSourcesPressure) {
  Particles p;
  p.position = {{1.0, 2.0}, {9.0, 3.0}, {-1.0, 2.0}};  // two real particles, one ghost
  p.soil = 1;
  p.real = 2;
  p.pore_pressure.assign(3, 0.0);
  p.ghost_source = {0};
  p.ghost_offset = {0.0};
  assign_pore_pressures(p, sloping_line(WaterTable::Head::hydrostatic), 10.0, 1);
  EXPECT_DOUBLE_EQ(p.pore_pressure[0], 1000.0 * 10.0 * 8.0);
  EXPECT_DOUBLE_EQ(p.pore_pressure[1], 1000.0 * 10.0 * 7.0);
  EXPECT_EQ(p.pore_pressure[2], p.pore_pressure[0]);
}

}  // namespace
}  // namespace slopesph
