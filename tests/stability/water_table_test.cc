// Limit equilibrium with a water table (issue 17 item 2): Bishop's simplified method in effective
// stress, sum[(c' b + (W - u b) tan(phi')) / m_alpha], against the infinite slope.
//
// Infinite slope of inclination beta, slip plane at vertical depth z, water table parallel to the
// surface at vertical height h above the plane. Per unit area of the plane, the normal stress is
// gamma_bar z cos^2(beta) and the shear stress gamma_bar z sin(beta) cos(beta), gamma_bar z =
// gamma (z - h) + gamma_sat h the weight per unit horizontal area, so
//   F = [c' + (gamma_bar z cos^2(beta) - u) tan(phi')] / (gamma_bar z sin(beta) cos(beta))
// (Duncan & Wright 2014, sec. 6.3). The pore pressure on the plane depends on its definition
// (solver/pore_pressure.h): hydrostatic below the line, u = gamma_w h; steady seepage parallel
// to the slope, u = gamma_w h cos^2(beta) (the equipotentials are normal to the flow). For an
// infinite slope Bishop's slices give exactly this F (their vertical equilibrium with horizontal
// side forces is the plane's), so the first test holds them to round-off.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "solver/geometry.h"
#include "solver/pore_pressure.h"
#include "stability/bishop.h"
#include "stability/limit_equilibrium.h"

namespace slopesph::stability {
namespace {

constexpr double kG = kStandardGravity;
constexpr double kDry = 1800.0, kSaturated = 2000.0, kWater = 1000.0;  // kg/m^3

struct InfiniteSlope {
  double beta;  // rad
  double z, h;  // m: slip plane depth, water table height above it (vertical)
  double cohesion, tan_phi;
};

double closed_form(const InfiniteSlope& s, double u) {
  const double weight = kG * (kDry * (s.z - s.h) + kSaturated * s.h);  // Pa, gamma_bar z
  const double c = std::cos(s.beta), sn = std::sin(s.beta);
  return (s.cohesion + (weight * c * c - u) * s.tan_phi) / (weight * sn * c);
}

// A 100 m length of the slope, falling towards +x, cut into 50 slices on the plane; the
// "circle" is one of radius 1e7 m tangent to the plane at the mass's middle, so that each
// slice's lever is sin(beta) to 1e-5.
double bishop_on_plane(const InfiniteSlope& s, WaterTable::Head head) {
  const double t = std::tan(s.beta), length = 100.0, b = length / 50;
  WaterTable water;  // parallel to the plane y = -t x, h above it
  water.vertices = {{-1.0, s.h + t}, {length + 1.0, s.h - t * (length + 1.0)}};
  water.water_density = kWater;
  water.head = head;
  SlipMass mass;
  for (int k = 0; k < 50; ++k) {
    const double x = (k + 0.5) * b, base = -t * x;
    Slice slice{x, b, s.z * b, base, -t, base + 0.5 * s.z};
    slice.submerged_area = s.h * b;
    slice.submerged_centroid_y = base + 0.5 * s.h;
    slice.base_head = pressure_head(water, Vec2(x, base));
    mass.slices.push_back(slice);
  }
  const double r = 1.0e7;
  const Vec2 middle(0.5 * length, -t * 0.5 * length);
  const SlipCircle circle{middle + r * Vec2(std::sin(s.beta), std::cos(s.beta)), r};
  const Strength strength{s.cohesion, s.tan_phi, kDry * kG, kSaturated * kG, kWater * kG};
  return bishop_factor_of_safety(mass, circle, strength, 0.0);
}

TEST(WaterTableStability, BishopSlicesOnAPlaneAreTheInfiniteSlope) {
  const InfiniteSlope slope{26.0 * kPi / 180.0, 6.0, 4.0, 8000.0, std::tan(32.0 * kPi / 180.0)};
  const double cos2 = std::pow(std::cos(slope.beta), 2);
  const double gamma_w = kWater * kG;
  const double hydrostatic = bishop_on_plane(slope, WaterTable::Head::hydrostatic);
  const double seepage = bishop_on_plane(slope, WaterTable::Head::parallel_seepage);
  const double hydrostatic_exact = closed_form(slope, gamma_w * slope.h);
  const double seepage_exact = closed_form(slope, gamma_w * slope.h * cos2);
  std::printf(
      "[validation] infinite slope, Bishop slices: hydrostatic F %.6f (closed form "
      "%.6f), parallel seepage F %.6f (%.6f), dry %.6f\n",
      hydrostatic, hydrostatic_exact, seepage, seepage_exact, closed_form(slope, 0.0));
  // 1e-5: the levers of a 1e7 m circle over a 100 m mass (L / R); the rest is the iteration's
  // 1e-9.
  EXPECT_NEAR(hydrostatic / hydrostatic_exact, 1.0, 1e-5);
  EXPECT_NEAR(seepage / seepage_exact, 1.0, 1e-5);
  // The two definitions differ by gamma_w h sin^2(beta) tan(phi) in the numerator: 9 % here.
  EXPECT_GT(seepage / hydrostatic - 1.0, 0.05);
}

// The slope scenario with the phreatic line on its ground surface (fully saturated, seepage
// parallel to the face), c' = 0: every shallow slip of the face has the infinite slope's F, which
// no longer depends on the depth, F = (cos^2(beta) - gamma_w / gamma_sat) tan(phi') /
// (sin(beta) cos(beta)) (hydrostatic) or (1 - gamma_w / gamma_sat) tan(phi') / tan(beta)
// (parallel seepage), and the circle search must find it.
Scenario saturated_slope(WaterTable::Head head) {
  Scenario s;
  s.geometry.slope = {20.0, 20.0 * kPi / 180.0, 20.0, 20.0, 5.0};
  Material& m = s.materials[0];
  m.density = kDry;
  m.saturated_density = kSaturated;
  m.cohesion_peak = m.cohesion_residual = 0.0;
  m.friction_angle_peak = m.friction_angle_residual = 35.0 * kPi / 180.0;
  for (const Vec2& v : soil_polygon(s.geometry))
    if (v.y() > 0.0) s.water_table.vertices.push_back(v);
  std::sort(s.water_table.vertices.begin(), s.water_table.vertices.end(),
            [](const Vec2& a, const Vec2& b) { return a.x() < b.x(); });
  s.water_table.water_density = kWater;
  s.water_table.head = head;
  return s;
}

TEST(WaterTableStability, CircleSearchOnASaturatedFaceFindsTheInfiniteSlope) {
  const double beta = 20.0 * kPi / 180.0, tan_phi = std::tan(35.0 * kPi / 180.0);
  const double c = std::cos(beta), sn = std::sin(beta), ratio = kWater / kSaturated;
  const double hydrostatic_exact = (c * c - ratio) * tan_phi / (sn * c);
  const double seepage_exact = (1.0 - ratio) * tan_phi * c / sn;
  const LimitEquilibriumOptions options;
  const LimitEquilibriumResult hydrostatic =
      analyse(saturated_slope(WaterTable::Head::hydrostatic), options);
  const LimitEquilibriumResult seepage =
      analyse(saturated_slope(WaterTable::Head::parallel_seepage), options);
  ASSERT_TRUE(hydrostatic.found);
  ASSERT_TRUE(seepage.found);
  const double f_h = hydrostatic.critical.factor_of_safety;
  const double f_s = seepage.critical.factor_of_safety;
  std::printf(
      "[validation] saturated 20-degree face, circle search: hydrostatic F %.4f (infinite "
      "slope %.4f, %+.2f %%), parallel seepage F %.4f (%.4f, %+.2f %%)\n",
      f_h, hydrostatic_exact, 100 * (f_h / hydrostatic_exact - 1), f_s, seepage_exact,
      100 * (f_s / seepage_exact - 1));
  // A circle is not a plane: the shallowest admissible one (1 % of the relief deep) bends
  // through the face, and the toe and crest platforms around it add resistance, so F lies
  // above the infinite slope's, within 2 %.
  EXPECT_GE(f_h, hydrostatic_exact * (1.0 - 1e-6));
  EXPECT_LE(f_h, hydrostatic_exact * 1.02);
  EXPECT_GE(f_s, seepage_exact * (1.0 - 1e-6));
  EXPECT_LE(f_s, seepage_exact * 1.02);
}

TEST(WaterTableStability, ALineBelowEveryCircleChangesNothing) {
  Scenario dry;
  Scenario deep = dry;
  deep.water_table.vertices = {{-10.0, -5.0}, {200.0, -5.0}};  // below the rigid base
  deep.materials[0].saturated_density = 2100.0;
  const double f_dry = analyse(dry, {}).critical.factor_of_safety;
  const double f_deep = analyse(deep, {}).critical.factor_of_safety;
  EXPECT_EQ(f_dry, f_deep);  // no slice is below the line: the same sums, bit for bit
}

}  // namespace
}  // namespace slopesph::stability
