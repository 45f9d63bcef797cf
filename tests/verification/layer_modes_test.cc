// validation.md sections 3 and 4 in free vibration: a layer of height H on the rigid base, started
// in its first mode v_x(y) = V0 sin(pi y / 2H), vibrates at f1 = Vs / 4H and, with Rayleigh
// damping, decays with the logarithmic decrement of xi(w1) = alpha / (2 w1) + beta w1 / 2.
#include <gtest/gtest.h>

#include "tests/verification/layer.h"
#include "tests/verification/report.h"

namespace slopesph::testing {
namespace {

const double kOmega1 = 2.0 * kPi * layer_fundamental_hz();

// xi(w) = alpha / (2 w) + beta w / 2 at the frequency the layer really vibrates at (2.9 % below
// Vs / 4H at 1 m, see above), so that the check isolates damping from lattice dispersion.
double ratio_at_measured(const RayleighDamping& damping, const FreeVibration& fv) {
  return rayleigh_ratio(damping, 2.0 * kPi * fv.frequency_hz);
}
// 3 %: peaks are read off a trace sampled every step, and the lattice's mode 1 carries a little
// of the higher modes, which decay at other rates.
constexpr double kDecayTolerance = 0.03;

TEST(LayerModes, UndampedLayerVibratesAtQuarterWavelengthFrequency) {
  ASSERT_NEAR(layer_fundamental_hz(), 3.588, 0.001);  // validation.md section 3 example
  const FreeVibration coarse = vibrate_in_mode_one({0.0, 0.0}, 1.5, 1.0);
  const FreeVibration fine = vibrate_in_mode_one({0.0, 0.0}, 1.5, 0.5);
  // validation.md section 3: f1 within about 3 %. The fixed base particles pin the motion at the
  // first base row, dp / 2 below the soil, so the layer acts dp / 2 taller: a first-order error
  // of about dp / (2H) that must shrink with the spacing.
  expect_relative("layer f1 (Hz), dp = 1 m", coarse.frequency_hz, layer_fundamental_hz(), 0.03);
  expect_relative("layer f1 (Hz), dp = 0.5 m", fine.frequency_hz, layer_fundamental_hz(), 0.03);
  EXPECT_LT(relative_error(fine.frequency_hz, layer_fundamental_hz()),
            0.75 * relative_error(coarse.frequency_hz, layer_fundamental_hz()))
      << "f1 must converge with the spacing";
  // Leapfrog is non-dissipative and viscosity is off: the measured ratio must be far below the
  // 5 % used in the damped cases, or those would measure the scheme, not Rayleigh damping.
  EXPECT_LT(coarse.damping_ratio, 0.002);
  EXPECT_LT(fine.damping_ratio, 0.002);
}

TEST(LayerModes, MassProportionalDampingDecaysAtAlphaOverTwoOmega) {
  const RayleighDamping mass{2.0 * 0.05 * kOmega1, 0.0};  // xi(w1) = 5 %
  const FreeVibration fv = vibrate_in_mode_one(mass, 1.5);
  expect_relative("mass-proportional xi(w1)", fv.damping_ratio, ratio_at_measured(mass, fv),
                  kDecayTolerance);
}

TEST(LayerModes, StiffnessProportionalDampingDecaysAtBetaOmegaOverTwo) {
  const RayleighDamping stiffness{0.0, 2.0 * 0.05 / kOmega1};  // xi(w1) = 5 %
  const FreeVibration fv = vibrate_in_mode_one(stiffness, 1.5);
  expect_relative("stiffness-proportional xi(w1)", fv.damping_ratio,
                  ratio_at_measured(stiffness, fv), kDecayTolerance);
}

TEST(LayerModes, LargeStiffnessDampingStaysStableWithTheDampedStepLimit) {
  // beta = 0.005 s: xi = 5.6 % at w1 but about 5.7 at the lattice's highest frequency 2 Vp / dp,
  // where the undamped CFL step would be unstable (sph-solids.md). The damped step limit must
  // keep the run bounded and the mode-1 decay right.
  const RayleighDamping heavy{0.0, 0.005};
  const FreeVibration fv = vibrate_in_mode_one(heavy, 1.5);
  expect_relative("large-beta xi(w1)", fv.damping_ratio, ratio_at_measured(heavy, fv),
                  kDecayTolerance);
}

}  // namespace
}  // namespace slopesph::testing
