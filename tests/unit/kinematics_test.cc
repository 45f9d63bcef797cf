// Continuum kinematics of the stress update: strain rate and spin from the velocity gradient,
// the Jaumann rate under a rigid rotation, Hooke's law in plane strain with sigma_zz carried.
#include <cmath>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "solver/elasticity.h"
#include "solver/kinematics.h"

namespace slopesph {
namespace {

Eigen::Matrix2d velocity_gradient() {
  Eigen::Matrix2d L;  // L_ab = dv_a / dx_b, 1/s
  L << 0.02, -0.13, 0.07, -0.05;
  return L;
}

TEST(Kinematics, StrainIncrementIsTheSymmetricPartTimesDt) {
  const Eigen::Matrix2d L = velocity_gradient();
  const double dt = 1e-3;
  const StrainIncrement d = strain_increment(L, dt);
  const Eigen::Matrix2d D = 0.5 * (L + L.transpose()) * dt;
  // Tolerance: one rounding of products of order 1e-4.
  EXPECT_NEAR(d.xx, D(0, 0), 1e-19);
  EXPECT_NEAR(d.yy, D(1, 1), 1e-19);
  EXPECT_NEAR(d.xy, D(0, 1), 1e-19);  // tensor shear, half the engineering shear
}

TEST(Kinematics, SpinIsTheAntisymmetricPart) {
  const Eigen::Matrix2d L = velocity_gradient();
  const Eigen::Matrix2d W = 0.5 * (L - L.transpose());
  EXPECT_NEAR(spin(L), W(0, 1), 1e-17);  // round-off
  // Rigid counter-clockwise rotation at Omega: v = (-Omega y, Omega x), so spin = -Omega
  // with W = [[0, w], [-w, 0]].
  Eigen::Matrix2d rotation;
  rotation << 0.0, -0.4, 0.4, 0.0;
  EXPECT_EQ(spin(rotation), -0.4);
  const StrainIncrement none = strain_increment(rotation, 0.1);
  EXPECT_EQ(none.xx, 0.0);
  EXPECT_EQ(none.yy, 0.0);
  EXPECT_EQ(none.xy, 0.0);
}

TEST(Kinematics, JaumannTermIsTheCommutatorOfSpinAndStress) {
  const Stress s{-2.0e5, -3.0e5, -2.5e5, 4.0e4};
  const double w = 0.3, dt = 1e-3;
  Eigen::Matrix2d W;
  W << 0.0, w, -w, 0.0;
  const Eigen::Matrix2d expected = (W * s.in_plane() - s.in_plane() * W) * dt;
  const Stress r = jaumann_rotation(s, w, dt);
  // Tolerance: round-off of products of order 1e2 Pa.
  EXPECT_NEAR(r.xx, expected(0, 0), 1e-10);
  EXPECT_NEAR(r.yy, expected(1, 1), 1e-10);
  EXPECT_NEAR(r.xy, expected(0, 1), 1e-10);
  EXPECT_EQ(r.zz, 0.0);  // the out-of-plane axis is the rotation axis
}

TEST(Kinematics, JaumannRateUnderRigidRotationCoRotatesTheStress) {
  // Rotating by theta = pi/2 in N explicit steps: the stress must follow R sigma R^T and keep its
  // invariants. Each explicit step scales the deviator by sqrt(1 + (2 w dt)^2), so after N steps
  // the relative drift is at most exp(2 theta^2 / N) - 1 = 4.9e-4 for N = 10^4.
  const double omega = 0.5, theta = 0.5 * kPi;
  const int steps = 10000;
  const double dt = theta / omega / steps;
  const Stress start{-1.0e5, -4.0e5, -2.0e5, 5.0e4};
  Stress s = start;
  Eigen::Matrix2d L;
  L << 0.0, -omega, omega, 0.0;
  for (int k = 0; k < steps; ++k) s = s + jaumann_rotation(s, spin(L), dt);

  const double drift = std::exp(2.0 * theta * theta / steps) - 1.0;
  const double radius = std::hypot(0.5 * (start.xx - start.yy), start.xy);  // Mohr circle, Pa
  // Trace: exactly conserved by each increment (+2 r xy - 2 r xy), round-off only.
  EXPECT_NEAR(s.xx + s.yy, start.xx + start.yy, 1e-6);
  EXPECT_EQ(s.zz, start.zz);
  EXPECT_NEAR(std::hypot(0.5 * (s.xx - s.yy), s.xy), radius, drift * radius);
  Eigen::Matrix2d R;
  R << std::cos(theta), -std::sin(theta), std::sin(theta), std::cos(theta);
  const Eigen::Matrix2d rotated = R * start.in_plane() * R.transpose();
  EXPECT_LT((s.in_plane() - rotated).norm(), 2.0 * drift * radius);  // + phase error of same order
}

TEST(Kinematics, HookePlaneStrainCarriesSigmaZz) {
  const Material m;  // seed soil: E = 389 MPa, nu = 0.466
  const ElasticConstants e = elastic_constants(m);
  const double E = m.youngs_modulus, nu = m.poisson_ratio;
  const StrainIncrement d{1e-4, -3e-4, 2e-4};
  const Stress s = hooke_increment(e, d);
  const double scale = 1e-12 * E * 1e-3;  // Pa: round-off of stresses of order E * 1e-4
  // Plane strain (eps_zz = 0): sigma_zz = nu (sigma_xx + sigma_yy), not zero.
  EXPECT_NEAR(s.zz, nu * (s.xx + s.yy), scale);
  // Inverting with 3D compliance gives the strains back (Hooke, E and nu).
  EXPECT_NEAR((s.xx - nu * (s.yy + s.zz)) / E, d.xx, 1e-15);
  EXPECT_NEAR((s.yy - nu * (s.xx + s.zz)) / E, d.yy, 1e-15);
  EXPECT_NEAR((s.zz - nu * (s.xx + s.yy)) / E, 0.0, 1e-15);
  EXPECT_NEAR(s.xy, E / (1.0 + nu) * d.xy, scale);  // 2 G eps_xy
}

TEST(Kinematics, ElasticConstantsAndWaveSpeedsOfTheSeedSoil) {
  const Material m;
  // validation.md section 2: Vs = 287.1 m/s, Vp = 1137.7 m/s, printed to 0.1 m/s.
  EXPECT_NEAR(shear_wave_speed(m), 287.1, 0.05);
  EXPECT_NEAR(p_wave_speed(m), 1137.7, 0.05);
  const ElasticConstants e = elastic_constants(m);
  const double E = m.youngs_modulus, nu = m.poisson_ratio;
  // M = E (1 - nu) / ((1 + nu)(1 - 2 nu)), K = E / (3 (1 - 2 nu)); round-off tolerance.
  EXPECT_NEAR(e.p_wave, E * (1 - nu) / ((1 + nu) * (1 - 2 * nu)), 1e-9 * e.p_wave);
  EXPECT_NEAR(e.bulk, E / (3 * (1 - 2 * nu)), 1e-9 * e.bulk);
}

TEST(Kinematics, StrainEnergyOfUniaxialStrain) {
  // eps_xx = eps only: sigma = (M eps, lambda eps, lambda eps), energy density M eps^2 / 2.
  const ElasticConstants e = elastic_constants(Material{});
  const double eps = 1e-4;
  const Stress s = hooke_increment(e, {eps, 0.0, 0.0});
  EXPECT_NEAR(strain_energy_density(e, s), 0.5 * e.p_wave * eps * eps,
              1e-9 * 0.5 * e.p_wave * eps * eps);  // round-off of the compliance form
}

}  // namespace
}  // namespace slopesph
