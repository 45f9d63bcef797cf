// validation.md section 1: geostatic stress after gravity loading of a laterally confined column:
// sigma_yy = -rho g z and sigma_xx = sigma_zz = K0 sigma_yy with K0 = nu / (1 - nu) (plane strain).
#include <gtest/gtest.h>

#include "tests/verification/column.h"
#include "tests/verification/report.h"

namespace slopesph::testing {
namespace {

struct GeostaticResult {
  double worst_vertical_error = 0.0;  // max |sigma_yy / (-rho g z) - 1|, below the top two rows
  double worst_k0_error = 0.0;        // max |sigma_xx / sigma_yy / K0 - 1|
  double worst_zz_error = 0.0;        // max |sigma_zz / sigma_yy / K0 - 1|
  double bottom_row_error = 0.0;      // |sigma_yy / (-rho g z) - 1| of the row on the base
  double kinetic_energy_ratio = 0.0;
};

GeostaticResult load_column(double poisson_ratio) {
  const ColumnSpec spec{10.0, 20.0, 1.0};
  Scenario s = elastic_column(spec);
  s.material.poisson_ratio = poisson_ratio;
  s.gravity_loading = GravityLoading{};  // the seed's defaults: 5 s quarter-sine ramp, xi = 0.005
  s.gravity_loading.duration = 2.0;      // long enough for equilibrium at this size (checked below)
  SimulationImpl sim(s, {2});
  Observer quiet;
  const Summary summary = sim.run(quiet, CancelToken{});
  const Particles& p = sim.particles();
  const double k0 = poisson_ratio / (1.0 - poisson_ratio);
  const double weight = s.material.density * s.gravity_loading.gravity;
  GeostaticResult r;
  r.kinetic_energy_ratio = summary.gravity.kinetic_energy_ratio;
  for (std::size_t i = 0; i < p.soil; ++i) {
    const double depth = spec.height - p.position[i].y();
    if (depth < 2.0 * spec.spacing) continue;  // top two rows: the free surface smooths them
    const Stress& st = p.stress[i];
    const double vertical_error = std::abs(st.yy / (-weight * depth) - 1.0);
    r.worst_vertical_error = std::max(r.worst_vertical_error, vertical_error);
    r.worst_k0_error = std::max(r.worst_k0_error, std::abs(st.xx / st.yy / k0 - 1.0));
    r.worst_zz_error = std::max(r.worst_zz_error, std::abs(st.zz / st.yy / k0 - 1.0));
    if (p.position[i].y() < spec.spacing)
      r.bottom_row_error = std::max(r.bottom_row_error, vertical_error);
  }
  std::printf(
      "[validation] geostatic nu = %g: worst sigma_yy error %.2f %%, bottom row %.2f %%, "
      "worst K0 error %.2f %% (sigma_xx), %.2f %% (sigma_zz), KE ratio %.1e\n",
      poisson_ratio, 100 * r.worst_vertical_error, 100 * r.bottom_row_error, 100 * r.worst_k0_error,
      100 * r.worst_zz_error, r.kinetic_energy_ratio);
  return r;
}

TEST(Geostatic, SeedSoilMatchesK0AndOverburden) {
  const GeostaticResult r = load_column(0.466);  // seed Table 1: K0 = 0.8727
  // validation.md section 1 tolerances: sigma_yy within 2 % away from the top two rows, K0 within 3
  // %.
  EXPECT_LT(r.worst_vertical_error, 0.02);
  EXPECT_LT(r.bottom_row_error, 0.02) << "boundary particles must carry stress";
  EXPECT_LT(r.worst_k0_error, 0.03);
  EXPECT_LT(r.worst_zz_error, 0.03) << "plane strain carries sigma_zz = K0 sigma_yy";
  // Equilibrium: kinetic energy is a negligible fraction of the work of gravity.
  EXPECT_LT(r.kinetic_energy_ratio, 1e-4);
}

TEST(Geostatic, PoissonPointThreeTellsPlaneStrainFromPlaneStress) {
  const GeostaticResult r = load_column(0.3);  // K0 = 0.4286; plane stress would give 0.3
  EXPECT_LT(r.worst_vertical_error, 0.02);
  EXPECT_LT(r.worst_k0_error, 0.03);  // 0.3 / 0.4286 - 1 = -30 %: a plane-stress slip fails this
}

}  // namespace
}  // namespace slopesph::testing
