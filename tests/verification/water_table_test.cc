// A level deposit with a water table (issue 17 item 2): drained, hydrostatic pore pressure below
// the line, dry (or moist) soil above it and saturated soil below.
//  - Total stress: sigma_yy(y) = -integral_y^top rho(y') g dy' (rho the dry density above the
//    line, the saturated one below), the weight of everything above: the momentum equation takes
//    the total stress (solver/pore_pressure.h).
//  - Effective stress, sigma' = sigma + u I with u = rho_w g (y_w - y): a laterally confined
//    elastic column strains only vertically, so sigma'_xx = K0 sigma'_yy with K0 = nu / (1 - nu)
//    (validation.md section 1) acts on the effective stress, above and below the line. The total
//    ratio sigma_xx / sigma_yy below the line is then far from K0 (checked, so that the test
//    tells the two apart).
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "solver/pore_pressure.h"
#include "tests/verification/column.h"
#include "tests/verification/report.h"

namespace slopesph::testing {
namespace {

constexpr double kHeight = 20.0;      // m, the column's top
constexpr double kWaterTable = 12.0;  // m above the base: 8 m below the surface
constexpr double kWater = 1000.0;     // kg/m^3

struct Deposit {
  double dry, saturated;  // kg/m^3
};

Scenario deposit_scenario(const Deposit& d) {
  const ColumnSpec spec{10.0, kHeight, 1.0};
  Scenario s = elastic_column(spec);
  Material& m = s.materials[0];
  m.poisson_ratio = 0.3;  // K0 = 0.4286: the total ratio below the line is far from it
  m.density = d.dry;
  m.saturated_density = d.saturated;
  s.water_table.vertices = {{0.0, kWaterTable}, {spec.width, kWaterTable}};
  s.water_table.water_density = kWater;
  s.gravity_loading = GravityLoading{};
  s.gravity_loading.duration = 3.0;  // several of the column's periods (about 0.3 s)
  return s;
}

// -sigma_yy (Pa) at height y: the weight of the soil above, dry above the line, saturated below.
double overburden(const Deposit& d, double y) {
  const double g = kStandardGravity;
  if (y >= kWaterTable) return d.dry * g * (kHeight - y);
  return d.dry * g * (kHeight - kWaterTable) + d.saturated * g * (kWaterTable - y);
}

struct DepositErrors {
  double total_pair = 0.0;       // worst two-row mean of total sigma_yy against the overburden
  double effective_k0 = 0.0;     // worst sigma'_xx / sigma'_yy against K0
  double pore_pressure = 0.0;    // worst u against rho_w g (y_w - y), relative to the base's u
  double total_ratio_max = 0.0;  // the largest total sigma_xx / sigma_yy / K0 - 1
  double kinetic_energy_ratio = 0.0;
  int below = 0, above = 0;
};

DepositErrors measure(const Deposit& d) {
  const Scenario s = deposit_scenario(d);
  SimulationImpl sim(s, {2});
  Observer quiet;
  const Summary summary = sim.run(quiet, CancelToken{});
  const Particles& p = sim.particles();
  const double k0 = 0.3 / 0.7, spacing = s.discretization.particle_spacing;
  const double base_u = kWater * kStandardGravity * kWaterTable;
  DepositErrors e;
  e.kinetic_energy_ratio = summary.gravity.kinetic_energy_ratio;
  for (std::size_t i = 0; i < p.soil; ++i) {
    const double y = p.position[i].y();
    const double u = p.pore_pressure[i];
    e.pore_pressure =
        std::max(e.pore_pressure,
                 std::abs(u - kWater * kStandardGravity * std::max(0.0, kWaterTable - y)) / base_u);
    if (y > kHeight - 2.0 * spacing) continue;  // the top two rows (geostatic_test.cc)
    const Stress& effective = p.stress[i];
    (y < kWaterTable ? e.below : e.above) += 1;
    e.effective_k0 = std::max(e.effective_k0, std::abs(effective.xx / effective.yy / k0 - 1.0));
    e.total_ratio_max =
        std::max(e.total_ratio_max, ((effective.xx - u) / (effective.yy - u)) / k0 - 1.0);
    // Two-row means of the total stress with the particle a row below in the same column.
    for (std::size_t j = 0; j < p.soil; ++j) {
      if (std::abs(p.position[j].x() - p.position[i].x()) > 0.25 ||
          std::abs(y - p.position[j].y() - spacing) > 0.25)
        continue;
      const double mean = 0.5 * ((effective.yy - u) + (p.stress[j].yy - p.pore_pressure[j]));
      const double expected = -overburden(d, 0.5 * (y + p.position[j].y()));
      e.total_pair = std::max(e.total_pair, std::abs(mean / expected - 1.0));
    }
  }
  std::printf(
      "[validation] level deposit with a water table (dry %.0f, saturated %.0f kg/m^3): "
      "total sigma_yy two-row error %.2f %%, effective K0 error %.2f %%, u error %.1e, "
      "total ratio / K0 - 1 up to %.2f, KE ratio %.1e\n",
      d.dry, d.saturated, 100 * e.total_pair, 100 * e.effective_k0, e.pore_pressure,
      e.total_ratio_max, e.kinetic_energy_ratio);
  return e;
}

void expect_closed_forms(const DepositErrors& e) {
  EXPECT_GT(e.below, 50);
  EXPECT_GT(e.above, 20);
  // geostatic_test.cc's tolerances: the two-row mean of sigma_yy within 0.5 % (the odd-even
  // offset of the lattice averages out over two rows; the stress is continuous at the line,
  // only its gradient jumps), K0 within 3 %.
  EXPECT_LT(e.total_pair, 0.005);
  EXPECT_LT(e.effective_k0, 0.03);
  // u is the field at each particle's position under full gravity: exact up to round-off.
  EXPECT_LT(e.pore_pressure, 1e-12);
  // Below the line the total ratio is K0 + (1 - K0) u / |sigma_yy|, 44 % above K0 at the base
  // of the one-density deposit: the effective K0 check could not pass on the total stress.
  EXPECT_GT(e.total_ratio_max, 0.3);
  EXPECT_LT(e.kinetic_energy_ratio, 1e-4);
}

TEST(WaterTable, LevelDepositOfOneDensityCarriesItsWeightAndEffectiveK0) {
  expect_closed_forms(measure({1800.0, 1800.0}));
}

// Moist soil over saturated soil: the density jumps at the line (the pair sums are volume
// weighted, so a uniform stress gives no force across the jump: tests/unit/conjugate_test.cc).
TEST(WaterTable, MoistOverSaturatedDepositCarriesItsWeightAndEffectiveK0) {
  expect_closed_forms(measure({1700.0, 2000.0}));
}

}  // namespace
}  // namespace slopesph::testing
