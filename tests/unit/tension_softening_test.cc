// The tension cut-off (Rankine plane s1 <= sigma_t with associated flow, energy-and-boundaries.md
// section 3) and the linear softening from peak to residual of MohrCoulomb, element by element
// like the shear returns (mohr_coulomb_test.cc). Tension positive; s1 >= s2 >= s3 with sigma_zz.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "solver/elasticity.h"
#include "solver/kinematics.h"
#include "solver/mohr_coulomb.h"

namespace slopesph {
namespace {

ElasticConstants seed_soil() { return elastic_constants(Material{}); }  // seed Table 1
const Strength kPeak{143300.0, degrees_to_radians(5.9)}, kResidual{103100.0, degrees_to_radians(5.9)};
constexpr double kTension = 2.0e4;  // sigma_t, Pa
// Round-off for "on the plane": stresses ~1e6 Pa, a few operations of ~1e-10 Pa each.
constexpr double kOnPlane = 1e-8;  // Pa

// Principal stresses, descending, by Eigen's eigensolver (independent of the solver's formulas).
Eigen::Vector3d principal(const Stress& s) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(s.in_plane());
  Eigen::Vector3d v(solver.eigenvalues()[0], solver.eigenvalues()[1], s.zz);
  std::sort(v.data(), v.data() + 3, [](double a, double b) { return a > b; });
  return v;
}

MohrCoulomb with_cut_off(double softening = 0.0) {
  return MohrCoulomb(seed_soil(), kPeak, kResidual, 0.0, {kTension, softening});
}

// The elastic strain of a stress difference, C^-1 (a - b), principal components.
Eigen::Vector3d compliance(const ElasticConstants& e, const Eigen::Vector3d& ds) {
  return (ds - Eigen::Vector3d::Constant(e.lambda / (3.0 * e.lambda + 2.0 * e.shear) * ds.sum())) /
         (2.0 * e.shear);
}

TEST(TensionCutOff, PlaneReturnPutsTheMajorStressOnTheCutOff) {
  // Uniaxial-ish tension inside the shear surface: only s1 above sigma_t.
  const Stress trial{6.0e4, -1.0e5, -2.0e4, 1.0e4};
  const MohrCoulomb model = with_cut_off();
  ASSERT_LT(MohrCoulomb::yield_function(trial, kPeak), 0.0);
  std::uint8_t failed = 0;
  const PlasticReturn r = model.return_map(trial, failed);
  ASSERT_TRUE(r.yielded);
  EXPECT_EQ(failed, 0) << "tension does not drop the shear strength";
  const Eigen::Vector3d s = principal(r.stress), t = principal(trial);
  EXPECT_NEAR(s[0], kTension, kOnPlane);
  EXPECT_LT(s[1], kTension);
  // Associated flow on s1: the stress change is D (gamma, 0, 0), so s2 and s3 fall by
  // lambda gamma with gamma = (t1 - sigma_t) / (lambda + 2 G), and the in-plane direction stays.
  const ElasticConstants e = seed_soil();
  const double gamma = (t[0] - kTension) / (e.lambda + 2.0 * e.shear);
  EXPECT_NEAR(s[1], t[1] - e.lambda * gamma, kOnPlane);
  EXPECT_NEAR(s[2], t[2] - e.lambda * gamma, kOnPlane);
  EXPECT_NEAR(r.plastic_work, kTension * gamma, 1e-9 * kTension * gamma);
  EXPECT_NEAR(r.plastic_shear, gamma, 1e-12 * gamma);
  // The shear surface stays satisfied.
  EXPECT_LE(MohrCoulomb::yield_function(r.stress, kPeak), kOnPlane);
}

TEST(TensionCutOff, EdgeAndApexReturns) {
  const ElasticConstants e = seed_soil();
  const MohrCoulomb model = with_cut_off();
  // Biaxial tension in plane, zz compressed enough to stay below: the edge s1 = s2 = sigma_t.
  const Stress biaxial{8.0e4, 7.0e4, -3.0e5, 0.0};
  std::uint8_t failed = 0;
  const Eigen::Vector3d edge = principal(model.return_map(biaxial, failed).stress);
  EXPECT_NEAR(edge[0], kTension, kOnPlane);
  EXPECT_NEAR(edge[1], kTension, kOnPlane);
  EXPECT_LT(edge[2], kTension);
  // Hydrostatic tension above sigma_t: the apex, all three at sigma_t, with the plastic strain
  // the elastic strain of the difference.
  const Stress hydrostatic{5.0e4, 5.0e4, 5.0e4, 0.0};
  const PlasticReturn apex = model.return_map(hydrostatic, failed);
  for (double v : principal(apex.stress)) EXPECT_NEAR(v, kTension, kOnPlane);
  const Eigen::Vector3d plastic = compliance(e, Eigen::Vector3d::Constant(5.0e4 - kTension));
  EXPECT_NEAR(apex.plastic_work, kTension * plastic.sum(), 1e-9 * kTension * plastic.sum());
}

TEST(TensionCutOff, CompressionAndNoCutOffAreUntouched) {
  const Stress compression{-1.0e5, -2.0e5, -1.5e5, 2.0e4};
  std::uint8_t failed = 0;
  EXPECT_FALSE(with_cut_off().return_map(compression, failed).yielded);
  // Without a cut-off a tension below the apex (1.39 MPa) stands, as in the seed's model.
  const MohrCoulomb seed(seed_soil(), kPeak, kResidual, 0.0);
  const Stress tension{6.0e4, -1.0e5, -2.0e4, 1.0e4};
  EXPECT_FALSE(seed.return_map(tension, failed).yielded);
}

TEST(TensionCutOff, ShearThenTensionIsAdmissibleForBoth) {
  // Outside both the shear surface and the cut-off: the result satisfies both.
  const Stress trial{4.0e5, -2.0e5, 0.0, 1.0e5};
  ASSERT_GT(MohrCoulomb::yield_function(trial, kResidual), 0.0);
  std::uint8_t failed = 1;
  const PlasticReturn r = with_cut_off().return_map(trial, failed);
  EXPECT_LE(principal(r.stress)[0], kTension + kOnPlane);
  EXPECT_LE(MohrCoulomb::yield_function(r.stress, kResidual), kOnPlane);
}

TEST(Softening, StrengthFallsLinearlyWithAccumulatedStrainThenStaysResidual) {
  const MohrCoulomb model = with_cut_off(0.02);
  const Strength half = model.softened(0.01), past = model.softened(0.05);
  EXPECT_NEAR(half.cohesion, 0.5 * (kPeak.cohesion + kResidual.cohesion), 1e-9);
  EXPECT_NEAR(half.friction, kPeak.friction, 1e-15);  // equal angles
  EXPECT_EQ(past.cohesion, kResidual.cohesion);
  // Simple shear under a mean stress: each return lands on the surface of the strain accumulated
  // at its start, the accumulated strain grows by each return's plastic shear, and the flag is
  // set once the strain reaches 0.02.
  const ElasticConstants e = seed_soil();
  Stress stress{-3.0e5, -3.0e5, -3.0e5, 0.0};
  std::uint8_t failed = 0;
  double accumulated = 0.0;
  const double d_eps = 5e-4;  // tensor shear strain per increment
  bool reached_half = false;
  for (int k = 0; k < 200; ++k) {
    const double before = accumulated;
    const Stress trial = stress + hooke_increment(e, {0.0, 0.0, d_eps});
    const PlasticReturn r = model.return_map(trial, failed, accumulated);
    stress = r.stress;
    if (!r.yielded) continue;
    EXPECT_NEAR(accumulated - before, r.plastic_shear, 1e-15);
    const Strength now = before >= 0.02 ? kResidual : model.softened(before);
    EXPECT_NEAR(MohrCoulomb::yield_function(stress, now), 0.0, 1e-6) << k;  // Pa, round-off
    reached_half |= before > 0.005 && before < 0.015;
    EXPECT_EQ(failed != 0, accumulated >= 0.02) << k;
  }
  EXPECT_TRUE(reached_half) << "the loading must pass through the softening branch";
  EXPECT_EQ(failed, 1);
  // Fully softened: tau = c_R cos(phi) at zero mean-stress change (no dilation).
  EXPECT_NEAR(std::abs(stress.xy), kResidual.cohesion * std::cos(kResidual.friction) +
                                       3.0e5 * std::sin(kResidual.friction),
              1e-3);
}

}  // namespace
}  // namespace slopesph
