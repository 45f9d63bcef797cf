// Where each material lies (solver/materials.h): the last zone that contains a particle's
// starting point, materials[0] elsewhere, the base after its nearest soil particle.
#include <gtest/gtest.h>

#include "solver/elasticity.h"
#include "solver/materials.h"
#include "solver/particles.h"

namespace slopesph {
namespace {

Scenario layered_box() {
  Scenario s;
  s.geometry.type = Geometry::Type::polygon;
  s.geometry.vertices = {{0, 0}, {20, 0}, {20, 10}, {0, 10}};
  s.discretization.particle_spacing = 1.0;
  Material stiff, weak, lens;
  stiff.name = "stiff", stiff.density = 2100.0, stiff.youngs_modulus = 1.2e9;
  weak.name = "weak", weak.density = 1500.0;
  lens.name = "lens", lens.density = 1800.0;
  s.materials = {stiff, weak, lens};
  MaterialZone upper;  // y >= 4: weak
  upper.material = 1;
  upper.bottom = 4.0;
  MaterialZone pocket;  // a square in the weak layer, listed after it: lens
  pocket.material = 2;
  pocket.vertices = {{5, 5}, {9, 5}, {9, 9}, {5, 9}};
  s.material_zones = {upper, pocket};
  return s;
}

MaterialIndex expected_at(const Vec2& x) {
  if (x.x() > 5 && x.x() < 9 && x.y() > 5 && x.y() < 9) return 2;
  return x.y() >= 4.0 ? 1 : 0;
}

TEST(Materials, EachParticleTakesTheLastZoneThatHoldsItsStart) {
  const Scenario s = layered_box();
  const Particles p = build_particles(s);
  int counts[3] = {0, 0, 0};
  for (std::size_t i = 0; i < p.soil; ++i) {
    const MaterialIndex m = expected_at(p.position[i]);
    ASSERT_EQ(p.material[i], m) << "particle " << i << " at " << p.position[i].transpose();
    EXPECT_DOUBLE_EQ(p.density[i], s.materials[m].density);
    EXPECT_DOUBLE_EQ(p.mass[i], s.materials[m].density * 1.0);  // rho dp^2, dp = 1 m
    ++counts[m];
  }
  EXPECT_EQ(counts[2], 16);       // the 4 x 4 cells of the pocket
  EXPECT_EQ(counts[1], 6 * 20 - 16);
  EXPECT_EQ(counts[0], 4 * 20);
  for (std::size_t b = p.soil; b < p.real; ++b) EXPECT_EQ(p.material[b], 0) << "base " << b;
  const ParticleTable table = particle_table(p, s);
  EXPECT_EQ(table.material_names, (std::vector<std::string>{"stiff", "weak", "lens"}));
  EXPECT_EQ(table.material[0], p.material[0]);
}

TEST(Materials, TheBaseFollowsTheSoilAboveIt) {
  Scenario s = layered_box();
  MaterialZone left;  // the left half, all the way down: weak
  left.material = 1;
  left.vertices = {{-1, -1}, {10, -1}, {10, 11}, {-1, 11}};
  s.material_zones = {left};
  const Particles p = build_particles(s);
  for (std::size_t b = p.soil; b < p.real; ++b)
    EXPECT_EQ(p.material[b], p.position[b].x() < 10.0 ? 1 : 0) << "base " << b;
}

TEST(Materials, TheFastestSoilSetsTheWaveSpeedOfTheStep) {
  const Scenario s = layered_box();
  EXPECT_DOUBLE_EQ(fastest_p_wave_speed(s), p_wave_speed(s.materials[0]));
  EXPECT_GT(p_wave_speed(s.materials[0]), p_wave_speed(s.materials[1]));
  const std::vector<SoilModel> soils = soil_models(s);
  ASSERT_EQ(soils.size(), 3u);
  EXPECT_DOUBLE_EQ(soils[1].lateral_ratio, 0.466 / (1.0 - 0.466));
}

}  // namespace
}  // namespace slopesph
