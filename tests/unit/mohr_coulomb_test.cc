// Mohr-Coulomb element tests (seed eq. 17; return mapping of de Souza Neto, Peric & Owen 2008,
// ch. 8). Tension positive; principal stresses s1 >= s2 >= s3 include sigma_zz (plane strain).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "solver/elasticity.h"
#include "solver/kinematics.h"
#include "solver/mohr_coulomb.h"

namespace slopesph {
namespace {

ElasticConstants seed_soil() { return elastic_constants(Material{}); }  // seed Table 1

// A frictional soil where edges and apex are far apart: c = 10 kPa, phi = 30 deg.
const Strength kSand{1.0e4, degrees_to_radians(30.0)};

// Principal stresses, descending, computed independently of the solver (Eigen's eigensolver).
Eigen::Vector3d principal(const Stress& s) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(s.in_plane());
  Eigen::Vector3d v(solver.eigenvalues()[0], solver.eigenvalues()[1], s.zz);
  std::sort(v.data(), v.data() + 3, [](double a, double b) { return a > b; });
  return v;
}

// Yield function of the principal plane (a, b), seed eq. 17 written in principal stresses.
double plane_yield(const Eigen::Vector3d& s, int a, int b, const Strength& m) {
  return (s[a] - s[b]) + (s[a] + s[b]) * std::sin(m.friction) -
         2.0 * m.cohesion * std::cos(m.friction);
}

// Plastic volumetric strain of a return: C^-1 (trial - result) traced, = tr(d sigma) / (3 K).
double plastic_volumetric_strain(const ElasticConstants& e, const Stress& trial,
                                 const Stress& result) {
  return ((trial.xx - result.xx) + (trial.yy - result.yy) + (trial.zz - result.zz)) /
         (3.0 * e.bulk);
}

// Round-off tolerance for "on the surface": stresses ~1e6 Pa carry ~1e-10 Pa of rounding per
// operation; the decomposition, one linear solve and the recomposition stay below 1e-8 Pa.
constexpr double kOnSurface = 1e-8;  // Pa

PlasticReturn return_once(const MohrCoulomb& model, const Stress& trial) {
  std::uint8_t failed = 1;  // peak = residual in these tests: the flag does not matter
  return model.return_map(trial, failed);
}

TEST(MohrCoulomb, YieldFunctionClosedForms) {
  // Pure shear tau with zero mean stress: s1 = tau, s2 = 0, s3 = -tau, f = 2 tau - 2 c cos(phi).
  const Stress shear{0.0, 0.0, 0.0, 5.0e4};
  EXPECT_NEAR(MohrCoulomb::yield_function(shear, kSand), 1.0e5 - 2.0e4 * std::cos(kSand.friction),
              1e-9);  // Pa: round-off of one hypot
  // Hydrostatic tension at the apex c cot(phi) is exactly on the surface.
  const double apex = kSand.cohesion / std::tan(kSand.friction);
  EXPECT_NEAR(MohrCoulomb::yield_function({apex, apex, apex, 0.0}, kSand), 0.0, 1e-9);
}

TEST(MohrCoulomb, MainPlaneReturnLiesOnTheSurface) {
  const MohrCoulomb model(seed_soil(), kSand, kSand, 0.0);
  const Stress trial{-1.0e5, -5.0e5, -3.0e5, 1.5e5};  // s = -5e4, -3e5 (zz), -5.5e5 Pa
  ASSERT_GT(MohrCoulomb::yield_function(trial, kSand), 1e5);
  const PlasticReturn r = return_once(model, trial);
  EXPECT_TRUE(r.yielded);
  const Eigen::Vector3d s = principal(r.stress), t = principal(trial);
  EXPECT_NEAR(plane_yield(s, 0, 2, kSand), 0.0, kOnSurface);
  EXPECT_GT(s[0] - s[1], 1e4);  // a genuine main-plane case, away from the edges
  EXPECT_GT(s[1] - s[2], 1e4);
  EXPECT_NEAR(s[1], t[1], kOnSurface);  // dilation 0: the intermediate stress does not move
  // The return keeps the principal directions: tan 2theta = 2 xy / (xx - yy) is unchanged.
  EXPECT_NEAR(std::atan2(2.0 * r.stress.xy, r.stress.xx - r.stress.yy),
              std::atan2(2.0 * trial.xy, trial.xx - trial.yy), 1e-12);  // rad, round-off
}

TEST(MohrCoulomb, EdgeReturnWithTwoLargestEqual) {
  // s1 = s2 (sigma_xx = sigma_zz) under a strong vertical compression: the main-plane return would
  // push s1 below s2, so the stress returns to the edge where planes 1-3 and 2-3 meet.
  const MohrCoulomb model(seed_soil(), kSand, kSand, 0.0);
  const Stress trial{-5.0e4, -8.0e5, -5.0e4, 0.0};
  const PlasticReturn r = return_once(model, trial);
  const Eigen::Vector3d s = principal(r.stress);
  EXPECT_NEAR(s[0], s[1], kOnSurface);
  EXPECT_NEAR(plane_yield(s, 0, 2, kSand), 0.0, kOnSurface);
  EXPECT_NEAR(plane_yield(s, 1, 2, kSand), 0.0, kOnSurface);
  EXPECT_GT(s[1] - s[2], 1e4);  // not the apex
}

TEST(MohrCoulomb, EdgeReturnWithTwoSmallestEqual) {
  // s2 = s3 (sigma_yy = sigma_zz) with the horizontal stress unloaded: edge of planes 1-3 and 1-2.
  const MohrCoulomb model(seed_soil(), kSand, kSand, 0.0);
  const Stress trial{0.0, -6.0e5, -6.0e5, 0.0};
  const PlasticReturn r = return_once(model, trial);
  const Eigen::Vector3d s = principal(r.stress);
  EXPECT_NEAR(s[1], s[2], kOnSurface);
  EXPECT_NEAR(plane_yield(s, 0, 2, kSand), 0.0, kOnSurface);
  EXPECT_NEAR(plane_yield(s, 0, 1, kSand), 0.0, kOnSurface);
  EXPECT_GT(s[0] - s[1], 1e4);
}

TEST(MohrCoulomb, TrescaLimitWithoutFriction) {
  // phi = 0: f = s1 - s3 - 2c, no apex; any mean stress is admissible, the return keeps it.
  const Strength clay{5.0e4, 0.0};
  const MohrCoulomb model(seed_soil(), clay, clay, 0.0);
  const Stress tension{3.0e5, 2.0e5, 2.5e5, 0.0};  // s1 - s3 = 1e5 = 2c: on the surface
  EXPECT_NEAR(MohrCoulomb::yield_function(tension, clay), 0.0, 1e-9);
  const Stress trial{-1.0e5, -4.0e5, -2.5e5, 1.0e5};
  const PlasticReturn r = return_once(model, trial);
  const Eigen::Vector3d s = principal(r.stress);
  EXPECT_NEAR(s[0] - s[2], 2.0 * clay.cohesion, kOnSurface);
  EXPECT_NEAR(r.stress.mean(), trial.mean(), kOnSurface);
}

TEST(MohrCoulomb, ApexReturnUnderHydrostaticTension) {
  const MohrCoulomb model(seed_soil(), kSand, kSand, 0.0);
  const double apex = kSand.cohesion / std::tan(kSand.friction);  // 17.3 kPa
  for (const Stress& trial :
       {Stress{1.0e6, 1.0e6, 1.0e6, 0.0}, Stress{2.0e5, 3.0e5, 2.5e5, 2.0e4}}) {
    const PlasticReturn r = return_once(model, trial);
    EXPECT_TRUE(r.yielded);
    // Tolerance: round-off of c / tan(phi) and the recomposition.
    EXPECT_NEAR(r.stress.xx, apex, kOnSurface);
    EXPECT_NEAR(r.stress.yy, apex, kOnSurface);
    EXPECT_NEAR(r.stress.zz, apex, kOnSurface);
    EXPECT_NEAR(r.stress.xy, 0.0, kOnSurface);
  }
}

TEST(MohrCoulomb, ElasticIncrementIsHooke) {
  // A geostatic state well inside the seed soil's surface plus a small strain increment: the
  // return passes Hooke's law through untouched (bitwise: the elastic branch returns the trial).
  const ElasticConstants e = seed_soil();
  const Material seed;
  const Strength peak{seed.cohesion_peak, seed.friction_angle_peak};
  const Strength residual{seed.cohesion_residual, seed.friction_angle_residual};
  const MohrCoulomb model(e, peak, residual, 0.0);
  const Stress start{-3.0e5, -3.5e5, -3.0e5, 1.0e4};
  const Stress increment = hooke_increment(e, {1e-5, -2e-5, 3e-5});
  const Stress trial = start + increment;
  std::uint8_t failed = 0;
  const PlasticReturn r = model.return_map(trial, failed);
  EXPECT_FALSE(r.yielded);
  EXPECT_EQ(failed, 0);
  EXPECT_EQ(r.plastic_shear, 0.0);
  EXPECT_EQ(r.stress.xx, trial.xx);
  EXPECT_EQ(r.stress.yy, trial.yy);
  EXPECT_EQ(r.stress.zz, trial.zz);
  EXPECT_EQ(r.stress.xy, trial.xy);
}

// Strain-driven simple shear from an isotropic stress -p0 (plane strain, tensor shear increments
// d eps_xy). With dilation 0 the mean and sigma_zz stay at -p0, so the shear stress is bounded
// by tau = c cos(phi) + p0 sin(phi) (seed eq. 17 with s1,3 = -p0 -/+ tau).
TEST(MohrCoulomb, SimpleShearDropsFromPeakToResidualOnce) {
  const ElasticConstants e = seed_soil();
  const Material seed;
  const Strength peak{seed.cohesion_peak, seed.friction_angle_peak};
  const Strength residual{seed.cohesion_residual, seed.friction_angle_residual};
  const MohrCoulomb model(e, peak, residual, 0.0);
  const double p0 = 2.0e5;  // Pa
  const double tau_peak = peak.cohesion * std::cos(peak.friction) + p0 * std::sin(peak.friction);
  const double tau_residual =
      residual.cohesion * std::cos(residual.friction) + p0 * std::sin(residual.friction);
  const double d_eps = 2e-6;  // per increment; 2 G d_eps = 530 Pa of shear stress
  Stress stress{-p0, -p0, -p0, 0.0};
  std::uint8_t failed = 0;
  int switches = 0;
  double max_tau = 0.0;
  for (int k = 0; k < 1500; ++k) {              // to eps_xy = 3e-3, about 5x the peak strain
    const double sign = k < 1000 ? 1.0 : -0.2;  // keep loading, then unload a little
    const std::uint8_t before = failed;
    stress = model.return_map(stress + hooke_increment(e, {0.0, 0.0, sign * d_eps}), failed).stress;
    switches += failed != before ? 1 : 0;
    max_tau = std::max(max_tau, stress.xy);
    if (k == 999) {
      EXPECT_NEAR(stress.xy, tau_residual, kOnSurface);  // on the residual plateau
      EXPECT_NEAR(stress.xx, -p0, kOnSurface);           // no dilation: no change of mean stress
      EXPECT_NEAR(stress.zz, -p0, kOnSurface);
    }
  }
  EXPECT_EQ(switches, 1);  // the flag is set once and never cleared, unloading included
  EXPECT_EQ(failed, 1);
  // The peak is reached within one increment (the trial that first crosses it is returned to the
  // residual surface): tau_peak - 2 G d_eps <= max tau <= tau_peak.
  EXPECT_LE(max_tau, tau_peak);
  EXPECT_GE(max_tau, tau_peak - 2.0 * e.shear * d_eps);
  // Unloading by 500 increments of 0.2 d_eps is elastic: tau falls by 2 G (100 d_eps).
  EXPECT_NEAR(stress.xy, tau_residual - 2.0 * e.shear * 100.0 * d_eps, 1e-3);  // Pa, round-off
}

TEST(MohrCoulomb, FailedParticleYieldsOnResidualBelowPeak) {
  const Strength peak{2.0e4, degrees_to_radians(30.0)}, residual{5.0e3, degrees_to_radians(10.0)};
  const MohrCoulomb model(seed_soil(), peak, residual, 0.0);
  const Stress between{-1.0e5, -1.9e5, -1.45e5, 0.0};  // inside peak, outside residual
  ASSERT_LT(MohrCoulomb::yield_function(between, peak), 0.0);
  ASSERT_GT(MohrCoulomb::yield_function(between, residual), 0.0);
  std::uint8_t intact = 0, failed = 1;
  EXPECT_FALSE(model.return_map(between, intact).yielded);
  EXPECT_EQ(intact, 0);
  const PlasticReturn r = model.return_map(between, failed);
  EXPECT_TRUE(r.yielded);
  EXPECT_EQ(failed, 1);
  EXPECT_NEAR(MohrCoulomb::yield_function(r.stress, residual), 0.0, kOnSurface);
}

TEST(MohrCoulomb, NonAssociatedFlowWithZeroDilationIsIsochoric) {
  const ElasticConstants e = seed_soil();
  const MohrCoulomb model(e, kSand, kSand, 0.0);
  const Stress trial{-1.0e5, -5.0e5, -3.0e5, 1.5e5};
  const PlasticReturn r = return_once(model, trial);
  ASSERT_GT(r.plastic_shear, 0.0);
  // No plastic volume change: the mean stress is kept. Tolerance relative to the plastic
  // shear: round-off (~1e-16 / 1e-5 of the strains involved).
  EXPECT_NEAR(plastic_volumetric_strain(e, trial, r.stress), 0.0, 1e-9 * r.plastic_shear);
  // Plastic work with flow (1, 0, -1) d_gamma: (s1 - s3) * (plastic shear) / 2.
  const Eigen::Vector3d s = principal(r.stress);
  EXPECT_NEAR(r.plastic_work, 0.5 * (s[0] - s[2]) * r.plastic_shear, 1e-9 * r.plastic_work);
}

TEST(MohrCoulomb, DilatantAndAssociatedFlow) {
  // Flow normal to the plastic potential g = s1 - s3 + (s1 + s3) sin(psi): the plastic strain
  // increment is d_gamma (1 + sin psi, 0, -(1 - sin psi)), so eps_v / gamma_p = sin(psi). psi = phi
  // is associated flow.
  const ElasticConstants e = seed_soil();
  const Stress trial{-1.0e5, -5.0e5, -3.0e5, 1.5e5};
  for (double psi_deg : {10.0, 30.0}) {
    const double psi = degrees_to_radians(psi_deg);
    const MohrCoulomb model(e, kSand, kSand, psi);
    const PlasticReturn r = return_once(model, trial);
    const Eigen::Vector3d s = principal(r.stress);
    EXPECT_NEAR(plane_yield(s, 0, 2, kSand), 0.0, kOnSurface);
    EXPECT_GT(s[0] - s[1], 1e4);
    EXPECT_GT(s[1] - s[2], 1e4);
    // Tolerance: round-off relative to the plastic strain.
    EXPECT_NEAR(plastic_volumetric_strain(e, trial, r.stress), std::sin(psi) * r.plastic_shear,
                1e-9 * r.plastic_shear)
        << "psi = " << psi_deg << " deg";
  }
}

// Every comparison with NaN fails, so without a guard a NaN trial stress falls through to the
// apex, c cot(phi) in all directions (1.39 MPa of tension for the seed soil): the NaN would be
// healed into a finite, wrong stress that the stability guard cannot see.
TEST(MohrCoulomb, NonFiniteTrialStressStaysNonFinite) {
  const MohrCoulomb model(seed_soil(), kSand, kSand, 0.0);
  const Stress trial{std::numeric_limits<double>::quiet_NaN(), -1e5, -1e5, 0.0};
  for (std::uint8_t failed : {std::uint8_t{0}, std::uint8_t{1}}) {
    const PlasticReturn r = model.return_map(trial, failed);
    EXPECT_TRUE(std::isnan(r.stress.xx + r.stress.yy + r.stress.zz + r.stress.xy));
  }
}

}  // namespace
}  // namespace slopesph
