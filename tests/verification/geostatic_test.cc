// validation.md section 1: geostatic stress after gravity loading of a laterally confined column:
// sigma_yy = -rho g z and sigma_xx = sigma_zz = K0 sigma_yy with K0 = nu / (1 - nu) (plane strain).
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "tests/verification/column.h"
#include "tests/verification/report.h"

namespace slopesph::testing {
namespace {

struct GeostaticResult {
  double worst_vertical_error = 0.0;  // max |mean sigma_yy of two rows / (-rho g z) - 1|
  double worst_row_offset = 0.0;      // max |sigma_yy + rho g z| / (rho g dp), one particle
  double worst_k0_error = 0.0;        // max |sigma_xx / sigma_yy / K0 - 1|
  double worst_zz_error = 0.0;        // max |sigma_zz / sigma_yy / K0 - 1|
  double bottom_row_error = 0.0;      // |sigma_yy / (-rho g z) - 1| of the row on the base
  double kinetic_energy_ratio = 0.0;
};

// Mean sigma_yy and depth of each lattice row, top row first, below the surface.
struct Row {
  double stress = 0.0, depth = 0.0;
  int count = 0;
};

std::vector<Row> rows_of(const Particles& p, const ColumnSpec& spec) {
  std::vector<Row> rows(static_cast<std::size_t>(std::lround(spec.height / spec.spacing)));
  for (std::size_t i = 0; i < p.soil; ++i) {
    const double depth = spec.height - p.position[i].y();
    Row& r = rows[static_cast<std::size_t>(std::floor(depth / spec.spacing))];
    r.stress += p.stress[i].yy;
    r.depth += depth;
    ++r.count;
  }
  for (Row& r : rows) r.stress /= r.count, r.depth /= r.count;
  return rows;
}

GeostaticResult load_column(double poisson_ratio) {
  const ColumnSpec spec{10.0, 20.0, 1.0};
  Scenario s = elastic_column(spec);
  s.materials[0].poisson_ratio = poisson_ratio;
  s.gravity_loading = GravityLoading{};  // the seed's defaults: 5 s quarter-sine ramp, xi = 0.005
  s.gravity_loading.duration = 2.0;      // long enough for equilibrium at this size (checked below)
  SimulationImpl sim(s, {2});
  Observer quiet;
  const Summary summary = sim.run(quiet, CancelToken{});
  const Particles& p = sim.particles();
  const double k0 = poisson_ratio / (1.0 - poisson_ratio);
  const double weight = s.materials[0].density * s.gravity_loading.gravity;
  GeostaticResult r;
  r.kinetic_energy_ratio = summary.gravity.kinetic_energy_ratio;
  for (std::size_t i = 0; i < p.soil; ++i) {
    const double depth = spec.height - p.position[i].y();
    if (depth < 2.0 * spec.spacing) continue;  // top two rows: the free surface smooths them
    const Stress& st = p.stress[i];
    r.worst_row_offset =
        std::max(r.worst_row_offset, std::abs(st.yy + weight * depth) / (weight * spec.spacing));
    r.worst_k0_error = std::max(r.worst_k0_error, std::abs(st.xx / st.yy / k0 - 1.0));
    r.worst_zz_error = std::max(r.worst_zz_error, std::abs(st.zz / st.yy / k0 - 1.0));
    if (p.position[i].y() < spec.spacing)
      r.bottom_row_error =
          std::max(r.bottom_row_error, std::abs(st.yy / (-weight * depth) - 1.0));
  }
  // The smooth field: each pair of adjacent rows below the top two, averaged.
  const std::vector<Row> rows = rows_of(p, spec);
  for (std::size_t k = 2; k + 1 < rows.size(); ++k) {
    const double stress = 0.5 * (rows[k].stress + rows[k + 1].stress);
    const double depth = 0.5 * (rows[k].depth + rows[k + 1].depth);
    r.worst_vertical_error = std::max(r.worst_vertical_error, std::abs(stress / (-weight * depth) - 1.0));
  }
  std::printf(
      "[validation] geostatic nu = %g: worst sigma_yy error %.2f %% (two-row mean), row offset "
      "%.3f rho g dp, bottom row %.2f %%, worst K0 error %.2f %% (sigma_xx), %.2f %% (sigma_zz), "
      "KE ratio %.1e\n",
      poisson_ratio, 100 * r.worst_vertical_error, r.worst_row_offset, 100 * r.bottom_row_error,
      100 * r.worst_k0_error, 100 * r.worst_zz_error, r.kinetic_energy_ratio);
  return r;
}

// Why two rows: the energy-conjugate CSPH operator (forces.h) has the odd-even mode of every
// collocated SPH scheme (first derivatives applied twice), and the free surface, where the
// correction is anisotropic (C_yy ~ 2 / rho in the top row), excites it: alternate rows sit about
// 0.1 rho g dp above and below -rho g z, the same at every depth below the surface, while the
// mean of two rows follows -rho g z to 0.1 %. The offset is O(dp) in absolute terms (1.6 kPa at
// 1 m for the seed soil, 0.8 kPa at 0.5 m), so its share of the stress shrinks with depth and
// with dp; it is bounded separately below.
TEST(Geostatic, SeedSoilMatchesK0AndOverburden) {
  const GeostaticResult r = load_column(0.466);  // seed Table 1: K0 = 0.8727
  // validation.md section 1 tolerances: sigma_yy within 2 % away from the top two rows (the
  // two-row mean, see above: it is within 0.5 %), K0 within 3 %.
  EXPECT_LT(r.worst_vertical_error, 0.005);
  // The odd-even offset: measured 0.10 rho g dp; 0.15 bounds it with the margin of the jitter
  // of the settled state.
  EXPECT_LT(r.worst_row_offset, 0.15);
  EXPECT_LT(r.bottom_row_error, 0.02) << "boundary particles must carry stress";
  EXPECT_LT(r.worst_k0_error, 0.03);
  EXPECT_LT(r.worst_zz_error, 0.03) << "plane strain carries sigma_zz = K0 sigma_yy";
  // Equilibrium: kinetic energy is a negligible fraction of the work of gravity.
  EXPECT_LT(r.kinetic_energy_ratio, 1e-4);
}

TEST(Geostatic, PoissonPointThreeTellsPlaneStrainFromPlaneStress) {
  const GeostaticResult r = load_column(0.3);  // K0 = 0.4286; plane stress would give 0.3
  EXPECT_LT(r.worst_vertical_error, 0.005);
  EXPECT_LT(r.worst_row_offset, 0.15);
  EXPECT_LT(r.worst_k0_error, 0.03);  // 0.3 / 0.4286 - 1 = -30 %: a plane-stress slip fails this
}

}  // namespace
}  // namespace slopesph::testing
