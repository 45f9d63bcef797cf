// Layered ground (two materials, placed by elevation): the closed forms of a two-layer profile.
//  - Geostatic: sigma_yy = -sum_k rho_k g t_k over the layers above, and sigma_xx = K0_k sigma_yy
//    with each layer's own K0 = nu_k / (1 - nu_k) (validation.md section 1, layer by layer).
//  - Free vibration: a soft layer (H1, Vs1, rho1) over a stiff one (H2, Vs2, rho2) on the rigid
//    base vibrates at the lowest w with tan(w H1 / Vs1) tan(w H2 / Vs2) = rho2 Vs2 / (rho1 Vs1):
//    u = A sin(k2 y) below the interface and B cos(k1 (H - y)) above it (free surface), with u
//    and the shear stress G du/dy continuous at the interface (Kramer 1996 ch. 7, the layered
//    shear beam).
#include <cmath>
#include <functional>
#include <vector>

#include <gtest/gtest.h>

#include "solver/elasticity.h"
#include "tests/verification/layer.h"
#include "tests/verification/report.h"

namespace slopesph::testing {
namespace {

constexpr double kInterface = 10.0;  // m above the base; the column is kLayerHeight = 20 m tall

Material stiff_soil() {
  Material m;
  m.name = "stiff";
  m.density = 2000.0;
  m.youngs_modulus = 8.0e8;
  m.poisson_ratio = 0.3;
  return m;  // Vs = 392 m/s
}

Material soft_soil() {
  Material m;
  m.name = "soft";
  m.density = 1610.0;
  m.youngs_modulus = 1.0e8;
  m.poisson_ratio = 0.466;
  return m;  // Vs = 145.5 m/s
}

// The soft layer over the stiff one, both elastic (strengths far above any stress here).
void make_two_layers(Scenario& s) {
  s.materials = {stiff_soil(), soft_soil()};
  for (Material& m : s.materials) m.cohesion_peak = m.cohesion_residual = 1e12;
  MaterialZone upper;
  upper.material = 1;
  upper.bottom = kInterface;
  s.material_zones = {upper};
}

double overburden(double y) {  // -sigma_yy (Pa) at height y, g = 9.80665
  const double g = kStandardGravity, top = kLayerHeight;
  const double soft = soft_soil().density, stiff = stiff_soil().density;
  if (y >= kInterface) return soft * g * (top - y);
  return soft * g * (top - kInterface) + stiff * g * (kInterface - y);
}

TEST(LayeredGround, TwoLayerColumnCarriesEachLayersOverburdenAndK0) {
  const ColumnSpec spec{10.0, kLayerHeight, 1.0};
  Scenario s = elastic_column(spec);
  make_two_layers(s);
  s.gravity_loading = GravityLoading{};
  s.gravity_loading.duration = 3.0;  // the soft layer's period is 0.5 s: several periods of ramp
  SimulationImpl sim(s, {2});
  Observer quiet;
  const Summary summary = sim.run(quiet, CancelToken{});
  const Particles& p = sim.particles();
  double worst_pair = 0.0, worst_k0 = 0.0, worst_y = 0.0;
  int soft = 0, stiff = 0;
  // Two-row means (the odd-even offset of geostatic_test.cc), below the top two rows.
  for (std::size_t i = 0; i < p.soil; ++i) {
    const double y = p.position[i].y();
    if (y > kLayerHeight - 2.0 * spec.spacing) continue;
    const Material& m = s.materials[p.material[i]];
    (m.name == "soft" ? soft : stiff) += 1;
    EXPECT_EQ(p.material[i], y > kInterface ? 1 : 0) << "particle " << i << " at y = " << y;
    const double k0 = m.poisson_ratio / (1.0 - m.poisson_ratio);
    worst_k0 = std::max(worst_k0, std::abs(p.stress[i].xx / p.stress[i].yy / k0 - 1.0));
    // With the particle one row down in the same column: the pairs start at the third and
    // fourth rows from the top, as geostatic_test.cc's.
    for (std::size_t j = 0; j < p.soil; ++j) {
      if (std::abs(p.position[j].x() - p.position[i].x()) > 0.25 ||
          std::abs(y - p.position[j].y() - spec.spacing) > 0.25)
        continue;
      const double mean = 0.5 * (p.stress[i].yy + p.stress[j].yy);
      const double expected = -overburden(0.5 * (y + p.position[j].y()));
      if (std::abs(mean / expected - 1.0) > worst_pair) worst_y = y;
      worst_pair = std::max(worst_pair, std::abs(mean / expected - 1.0));
    }
  }
  std::printf("[validation] two-layer column: worst two-row sigma_yy error %.2f %% (rows from "
              "y = %.1f m), worst K0 error %.2f %%, KE ratio %.1e\n",
              100 * worst_pair, worst_y, 100 * worst_k0, summary.gravity.kinetic_energy_ratio);
  EXPECT_GT(soft, 50);
  EXPECT_GT(stiff, 50);
  // geostatic_test.cc's tolerances: the two-row mean within 0.5 % (the interface included: the
  // stress is continuous there, only its gradient jumps; measured 0.42 % at the interface rows,
  // 0.18 % in a uniform column of the soft soil), K0 within 3 % in each layer (a particle
  // takes its own layer's K0: confined, its strain is purely vertical).
  EXPECT_LT(worst_pair, 0.005);
  EXPECT_LT(worst_k0, 0.03);
  EXPECT_LT(summary.gravity.kinetic_energy_ratio, 1e-4);
}

// The lowest root of tan(w H1 / Vs1) tan(w H2 / Vs2) = rho2 Vs2 / (rho1 Vs1), by bisection
// below the first pole of either tangent, where the left side rises from 0 to infinity.
double two_layer_fundamental_hz() {
  const double h1 = kLayerHeight - kInterface, h2 = kInterface;
  const double vs1 = shear_wave_speed(soft_soil()), vs2 = shear_wave_speed(stiff_soil());
  const double ratio = stiff_soil().density * vs2 / (soft_soil().density * vs1);
  const double pole = 0.5 * kPi / std::max(h1 / vs1, h2 / vs2);
  double low = 0.0, high = pole;
  for (int k = 0; k < 200; ++k) {
    const double w = 0.5 * (low + high);
    (std::tan(w * h1 / vs1) * std::tan(w * h2 / vs2) < ratio ? low : high) = w;
  }
  return 0.5 * (low + high) / (2.0 * kPi);
}

// The mode shape of that root, as the starting velocity field (m/s, peak about 0.01).
std::function<void(Particles&)> start_in_two_layer_mode(double f_hz) {
  const double w = 2.0 * kPi * f_hz;
  const double k1 = w / shear_wave_speed(soft_soil()), k2 = w / shear_wave_speed(stiff_soil());
  const double b = std::sin(k2 * kInterface) / std::cos(k1 * (kLayerHeight - kInterface));
  return [=](Particles& p) {
    for (std::size_t i = 0; i < p.soil; ++i) {
      const double y = p.position[i].y();
      const double u = y < kInterface ? std::sin(k2 * y) : b * std::cos(k1 * (kLayerHeight - y));
      p.velocity[i] = Vec2(0.01 * u / b, 0.0);
    }
  };
}

double measured_frequency_hz(double spacing) {
  Scenario s = elastic_layer({0.0, 0.0}, spacing);
  make_two_layers(s);
  auto displacement = [](const SimulationImpl& sim, std::size_t i, double) {
    return sim.particles().displacement[i].x();
  };
  const Trace tr = run_layer(
      s, 3.0, [](double) { return 0.0; }, start_in_two_layer_mode(two_layer_fundamental_hz()),
      displacement, /*elastic_base=*/true);  // a shaking run's base: the extrapolated one of
                                              // gravity loading pumps a mode at the interface
  const std::vector<double> up = upward_crossings(tr);
  return up.size() >= 2 ? static_cast<double>(up.size() - 1) / (up.back() - up.front()) : 0.0;
}

TEST(LayeredGround, SoftOverStiffLayerVibratesAtTheTwoLayerFrequency) {
  const double exact = two_layer_fundamental_hz();
  // The profile matters: a uniform soft or stiff 20 m layer is far from it (Vs / 4H).
  EXPECT_GT(relative_error(exact, shear_wave_speed(soft_soil()) / (4.0 * kLayerHeight)), 0.2);
  EXPECT_GT(relative_error(exact, shear_wave_speed(stiff_soil()) / (4.0 * kLayerHeight)), 0.2);
  const double coarse = measured_frequency_hz(1.0), fine = measured_frequency_hz(0.5);
  // layer_modes_test.cc's tolerance, 3 %: the base rows pin the motion dp / 2 below the soil, a
  // first-order error that must shrink with the spacing.
  expect_relative("two-layer f1 (Hz), dp = 1 m", coarse, exact, 0.03);
  expect_relative("two-layer f1 (Hz), dp = 0.5 m", fine, exact, 0.03);
  EXPECT_LT(relative_error(fine, exact), 0.75 * relative_error(coarse, exact))
      << "f1 must converge with the spacing";
}

}  // namespace
}  // namespace slopesph::testing
