// Boundaries of seed Figure 2: roller side walls by mirrored ghosts, periodic sides by shifted
// images, the rigid base's stress extrapolated from the soil it carries.
#include <cmath>

#include <gtest/gtest.h>

#include "solver/boundaries.h"
#include "solver/geometry.h"
#include "solver/kernel.h"

namespace slopesph {
namespace {

constexpr double kWidth = 6.0, kHeight = 4.0, kSpacing = 0.5;  // m
constexpr double kH = 1.2 * kSpacing;                          // m

Scenario box_model(SideBoundary sides) {
  Scenario s;
  s.geometry.type = Geometry::Type::polygon;
  s.geometry.vertices = {{0, 0}, {kWidth, 0}, {kWidth, kHeight}, {0, kHeight}};
  s.discretization.particle_spacing = kSpacing;
  s.discretization.side_boundary = sides;
  return s;
}

Particles with_ghosts(SideBoundary sides) {
  Particles p = build_particles(box_model(sides));
  make_ghosts(p, {0.0, kWidth}, 2.0 * kH);
  return p;
}

TEST(Boundaries, RollerWallsMirrorTheSoilWithinTheSupport) {
  Particles p = with_ghosts(SideBoundary::roller);
  // Lattice columns at 0.25 and 0.75 m lie within 2h = 1.2 m of each wall (1.25 m does not): 2 of
  // 12 columns per side, over the soil rows and the base rows.
  const std::size_t rows = static_cast<std::size_t>((kHeight / kSpacing) + 3);
  EXPECT_EQ(p.ghost_source.size(), 2u * 2u * rows);
  for (std::size_t i = 0; i < p.real; ++i) {
    p.velocity[i] = {0.1 + 0.01 * static_cast<double>(i), -0.2};
    p.stress[i] = {-1e5, -2e5, -1.5e5, 3e4 + static_cast<double>(i)};
  }
  update_ghosts(p);
  for (std::size_t g = 0; g < p.ghost_source.size(); ++g) {
    const std::size_t k = p.real + g, s = p.ghost_source[g];
    const double wall = p.ghost_offset[g];
    EXPECT_TRUE(wall == 0.0 || wall == kWidth);
    EXPECT_LT(std::abs(p.position[s].x() - wall), 2.0 * kH);
    // x -> 2 x_w - x, v_x -> -v_x, sigma_xy -> -sigma_xy (exact: negations and one sum).
    EXPECT_EQ(p.position[k].x(), 2.0 * wall - p.position[s].x());
    EXPECT_EQ(p.position[k].y(), p.position[s].y());
    EXPECT_EQ(p.velocity[k], Vec2(-p.velocity[s].x(), p.velocity[s].y()));
    EXPECT_EQ(p.stress[k].xy, -p.stress[s].xy);
    EXPECT_EQ(p.stress[k].xx, p.stress[s].xx);
    EXPECT_EQ(p.mass[k], p.mass[s]);
  }
}

TEST(Boundaries, PeriodicSidesShiftTheSoilUnchanged) {
  Particles p = with_ghosts(SideBoundary::periodic);
  for (std::size_t i = 0; i < p.real; ++i) p.velocity[i] = {0.3, 0.01 * static_cast<double>(i)};
  update_ghosts(p);
  for (std::size_t g = 0; g < p.ghost_source.size(); ++g) {
    const std::size_t k = p.real + g, s = p.ghost_source[g];
    const double shift = p.ghost_offset[g];
    EXPECT_EQ(std::abs(shift), kWidth);
    EXPECT_EQ(p.position[k].x(), p.position[s].x() + shift);
    EXPECT_EQ(p.velocity[k], p.velocity[s]);
  }
  for (std::size_t i = 0; i < p.soil; ++i) EXPECT_EQ(p.side_fixed[i], 0);  // nothing is held
}

TEST(Boundaries, GhostsCompleteTheKernelSupportAtTheWalls) {
  // With its mirror images, a particle next to a roller wall sits in an unbroken lattice: the
  // kernel gradients of its neighbours sum to zero in x (round-off, 1e-12 of one term's size).
  const Particles p = with_ghosts(SideBoundary::roller);
  const CubicSplineKernel w(kH);
  const NeighbourList list = find_neighbours(p.position, p.real, 2.0 * kH, 1);
  const double term = w.value(0.0) / kH;
  int checked = 0;
  for (std::size_t i = 0; i < p.soil; ++i) {
    if (p.position[i].x() > kSpacing || p.position[i].y() > kHeight - 2.0 * kH) continue;
    Vec2 sum = Vec2::Zero();
    for (std::uint32_t k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
      const Vec2 xij = p.position[i] - p.position[list.indices[k]];
      sum += w.gradient(xij, xij.norm());
    }
    EXPECT_LT(std::abs(sum.x()), 1e-12 * term) << "particle " << i;
    ++checked;
  }
  EXPECT_GT(checked, 3);
}

TEST(Boundaries, SideColumnsHoldHorizontalVelocity) {
  Particles p = build_particles(box_model(SideBoundary::roller));
  for (std::size_t i = 0; i < p.real; ++i) p.velocity[i] = p.acceleration[i] = Vec2(1.0, 2.0);
  enforce_side_walls(p);
  int held = 0;
  for (std::size_t i = 0; i < p.soil; ++i) {
    const double x = p.position[i].x();
    const bool side = x < kSpacing || x > kWidth - kSpacing;
    EXPECT_EQ(p.side_fixed[i], side ? 1 : 0);
    EXPECT_EQ(p.velocity[i], side ? Vec2(0.0, 2.0) : Vec2(1.0, 2.0));
    EXPECT_EQ(p.acceleration[i], side ? Vec2(0.0, 2.0) : Vec2(1.0, 2.0));
    held += side;
  }
  EXPECT_EQ(held, 2 * static_cast<int>(kHeight / kSpacing));
}

TEST(Boundaries, BaseStressExtrapolatesTheGeostaticField) {
  // Soil in equilibrium under the body force b = (b_x, -g): sigma_yy = -rho g (H - y),
  // sigma_xx = sigma_zz = K0 sigma_yy, sigma_xy = rho b_x (H - y). The base extrapolation adds the
  // hydrostatic increment over the depth below each neighbour, so a linear field continues into
  // the base exactly (round-off: 1e-9 of rho g H ~ 1e-4 Pa). Periodic sides: their images keep
  // sigma_xy, which roller mirrors reverse.
  Particles p = with_ghosts(SideBoundary::periodic);
  const double rho = 1610.0, g = 9.80665, bx = -2.0, k0 = 0.466 / (1.0 - 0.466);
  auto geostatic = [&](double y) {
    const double yy = -rho * g * (kHeight - y);
    return Stress{k0 * yy, yy, k0 * yy, rho * bx * (kHeight - y)};
  };
  for (std::size_t i = 0; i < p.soil; ++i) p.stress[i] = geostatic(p.position[i].y());
  update_ghosts(p);
  const NeighbourList list = find_neighbours(p.position, p.real, 2.0 * kH, 1);
  // The default soil: nu = 0.466, the K0 above.
  assign_base_stress(p, list, CubicSplineKernel(kH), Vec2(bx, -g), soil_models(Scenario{}), 1);
  const double tolerance = 1e-9 * rho * g * kHeight;
  int checked = 0;
  for (std::size_t b = p.soil; b < p.real; ++b) {
    if (p.position[b].y() < -2.0 * kH + 0.5 * kSpacing) continue;  // no soil within reach
    const Stress expected = geostatic(p.position[b].y());
    EXPECT_NEAR(p.stress[b].xx, expected.xx, tolerance) << "base particle " << b;
    EXPECT_NEAR(p.stress[b].yy, expected.yy, tolerance) << "base particle " << b;
    EXPECT_NEAR(p.stress[b].zz, expected.zz, tolerance) << "base particle " << b;
    EXPECT_NEAR(p.stress[b].xy, expected.xy, tolerance) << "base particle " << b;
    ++checked;
  }
  EXPECT_EQ(checked, 2 * static_cast<int>(kWidth / kSpacing));  // the two upper base rows
}

}  // namespace
}  // namespace slopesph
