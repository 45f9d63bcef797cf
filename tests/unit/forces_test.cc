// Momentum equation (seed eq. 7) with Monaghan (1989) artificial viscosity (seed eqs. 12-14) and
// the artificial stress of Gray, Monaghan & Swift (2001), through the solver's pair loop.
#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "solver/forces.h"
#include "solver/internal/half_pairs.h"
#include "tests/unit/particle_block.h"

namespace slopesph {
namespace {

using testing::kBlockDensity;
using testing::kBlockH;
using testing::kBlockSpacing;

MomentumParameters parameters(bool with_artificial_stress, double exponent = 4.0) {
  const CubicSplineKernel w(kBlockH);
  return {kBlockH, 1137.7, 0.5, 0.5, 0.1, with_artificial_stress, exponent, w.value(kBlockSpacing)};
}

struct Accelerations {
  std::vector<Vec2> internal, viscous;
};

Accelerations accelerations(const Particles& p, bool with_artificial_stress) {
  const testing::Pairs pairs = testing::pairs_of(p);
  Accelerations a;
  compute_stress_accelerations(p, pairs.list, pairs.cache, parameters(with_artificial_stress),
                               a.internal, a.viscous, 1);
  return a;
}

// Random stresses (compressive and tensile, with shear) and velocities on a disordered block.
Particles random_state(unsigned seed, int columns = 14, double jitter = 0.2) {
  Particles p = testing::particle_block(columns, 10, jitter, seed);
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> stress(-4e5, 1e5), speed(-0.5, 0.5);
  for (std::size_t i = 0; i < p.real; ++i) {
    p.stress[i] = {stress(random), stress(random), stress(random), 0.3 * stress(random)};
    p.artificial_stress[i] = artificial_stress(p.stress[i], p.density[i], 0.3);
    p.velocity[i] = {speed(random), speed(random)};
    p.density[i] *= 1.0 + 0.01 * speed(random);  // slightly compressed or dilated
  }
  return p;
}

Vec2 total_momentum_rate(const Particles& p, const std::vector<Vec2>& a, double& scale) {
  Vec2 total = Vec2::Zero();
  scale = 0.0;
  for (std::size_t i = 0; i < p.soil; ++i) {
    total += p.mass[i] * a[i];
    scale += p.mass[i] * a[i].norm();
  }
  return total;
}

TEST(Momentum, PairForcesConserveLinearMomentum) {
  // Every pair term is symmetric in (i, j) and multiplies grad_i W_ij = -grad_j W_ji, so the
  // forces cancel in pairs: sum m_i a_i = 0 to round-off (1e-12 of sum m_i |a_i|).
  const Particles p = random_state(3);
  for (bool with_artificial_stress : {false, true}) {
    const Accelerations a = accelerations(p, with_artificial_stress);
    for (const std::vector<Vec2>* part : {&a.internal, &a.viscous}) {
      double scale = 0.0;
      const Vec2 total = total_momentum_rate(p, *part, scale);
      EXPECT_GT(scale, 0.0);
      EXPECT_LT(total.norm(), 1e-12 * scale);
    }
  }
}

TEST(Momentum, UniformStressIsInEquilibriumInsideAndPushesTheSurfaceOut) {
  Particles p = testing::particle_block(16, 16, 0.0, 1);
  const Stress compression{-2e5, -2e5, -2e5, 0.0};
  for (Stress& s : p.stress) s = compression;
  const Accelerations a = accelerations(p, false);
  const std::size_t interior = 8 * 16 + 8, top = 15 * 16 + 8, right = 8 * 16 + 15;
  // Interior: the lattice neighbourhood is point-symmetric, so sum_j m_j grad W_ij vanishes
  // (round-off: 1e-12 of the one-sided value 2 p / (rho dp)).
  const double one_sided = 2.0 * 2e5 / (kBlockDensity * kBlockSpacing);
  EXPECT_LT(a.internal[interior].norm(), 1e-12 * one_sided);
  // Free surface: compression with no traction outside pushes the surface outward.
  EXPECT_GT(a.internal[top].y(), 0.1 * one_sided);
  EXPECT_NEAR(a.internal[top].x(), 0.0, 1e-12 * one_sided);
  EXPECT_GT(a.internal[right].x(), 0.1 * one_sided);
}

TEST(Momentum, LinearStressFieldGivesItsDivergenceThroughTheMomentMatrix) {
  // sigma_yy = rho g (y - H), the others zero: d sigma_yy / dy / rho = g upward. For a linear
  // field the symmetric form gives exactly (1/rho) grad(sigma) M_i on a point-symmetric lattice,
  // where M_i = sum_j V_j (x_j - x_i) (x) grad W_ij (the CSPH moment, ~I): checked to round-off.
  Particles p = testing::particle_block(16, 16, 0.0, 1);
  const double g = 9.80665, top = 16 * kBlockSpacing;
  for (std::size_t i = 0; i < p.real; ++i)
    p.stress[i] = Stress{0.0, kBlockDensity * g * (p.position[i].y() - top), 0.0, 0.0};
  const Accelerations a = accelerations(p, false);
  const testing::Pairs pairs = testing::pairs_of(p);
  const std::size_t i = 8 * 16 + 8;
  Eigen::Matrix2d moment = Eigen::Matrix2d::Zero();
  for (std::uint32_t k = pairs.list.offsets[i]; k < pairs.list.offsets[i + 1]; ++k) {
    const std::uint32_t j = pairs.list.indices[k];
    const Vec2 xij = p.position[i] - p.position[j];
    moment += (p.mass[j] / p.density[j]) * (p.position[j] - p.position[i]) *
              CubicSplineKernel(kBlockH).gradient(xij, xij.norm()).transpose();
  }
  EXPECT_NEAR(a.internal[i].x(), 0.0, 1e-12 * g);
  // Tolerance: round-off of ~40 pair terms of ~40 m/s^2 each (~1e-13 m/s^2), with margin.
  EXPECT_NEAR(a.internal[i].y(), g * moment(1, 1), 1e-10);
  // The moment matrix of the cubic spline at h = 1.2 dp is the identity to within a few percent.
  EXPECT_NEAR(moment(1, 1), 1.0, 0.05);
}

TEST(Momentum, ViscosityActsOnApproachingPairsOnlyAndDissipates) {
  Particles p = testing::particle_block(12, 12, 0.1, 2);
  const Vec2 centre(3.0, 3.0);
  for (std::size_t i = 0; i < p.real; ++i) p.velocity[i] = 0.01 * (p.position[i] - centre);
  // Uniform expansion: every pair separates, Pi_ij = 0 (the max(0, .) of seed eq. 13).
  for (const Vec2& a : accelerations(p, false).viscous) EXPECT_EQ(a, Vec2::Zero());
  // Uniform compression: every pair approaches; the viscous force does negative work.
  for (std::size_t i = 0; i < p.real; ++i) p.velocity[i] = -0.01 * (p.position[i] - centre);
  const Accelerations a = accelerations(p, false);
  double power = 0.0;
  for (std::size_t i = 0; i < p.soil; ++i) power += p.mass[i] * a.viscous[i].dot(p.velocity[i]);
  EXPECT_LT(power, 0.0);
}

TEST(Momentum, ArtificialStressActsOnTensilePrincipalStressesOnly) {
  const double rho = kBlockDensity, epsilon = 0.3;
  // All compressive: nothing to correct.
  const Stress compressive{-1e5, -3e5, -2e5, 5e4};
  const Stress none = artificial_stress(compressive, rho, epsilon);
  EXPECT_EQ(none.xx, 0.0);
  EXPECT_EQ(none.yy, 0.0);
  EXPECT_EQ(none.xy, 0.0);
  // One tensile principal stress T along n: R = -epsilon T / rho^2 n n^T (Gray et al. 2001).
  const Stress mixed{5e4, -2e5, -1e5, 8e4};
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(mixed.in_plane());
  const double tension = eigen.eigenvalues()[1];
  ASSERT_GT(tension, 0.0);
  ASSERT_LT(eigen.eigenvalues()[0], 0.0);
  const Vec2 n = eigen.eigenvectors().col(1);
  const Eigen::Matrix2d expected = -epsilon * tension / (rho * rho) * n * n.transpose();
  // Tolerance: round-off relative to epsilon T / rho^2 (~1e-2 Pa m^6/kg^2).
  EXPECT_LT((artificial_stress(mixed, rho, epsilon).in_plane() - expected).norm(),
            1e-12 * epsilon * tension / (rho * rho));
  EXPECT_EQ(artificial_stress(mixed, rho, epsilon).zz, 0.0);
}

// A regular block (a lattice: most receivers in regular groups of eight, momentum_pairs.cc) with
// random stresses, some tensile (artificial stress on), and velocities, on a half list.
struct HalfListCase {
  Particles p;
  NeighbourList list;
};

HalfListCase regular_block_on_half_list(unsigned seed) {
  HalfListCase c{random_state(seed, 40, 0.0), {}};
  c.list = find_neighbours(c.p.position, c.p.real, 2.0 * kBlockH, 1, c.p.soil);
  return c;
}

Accelerations half_list_accelerations(const Particles& p, const NeighbourList& list,
                                      double exponent = 4.0) {
  PairCache cache;
  compute_pair_cache(p, list, CubicSplineKernel(kBlockH), cache, 1);
  Accelerations a;
  compute_stress_accelerations(p, list, cache, parameters(true, exponent), a.internal, a.viscous,
                               1);
  return a;
}

TEST(Momentum, RegularGroupsGiveWhatOneReceiverAtATimeGives) {
  const HalfListCase c = regular_block_on_half_list(11);
  std::size_t grouped = 0;
  for (std::uint16_t count : c.list.groups) grouped += count > 0 ? kGroup : 0;
  ASSERT_GT(2 * grouped, c.p.soil) << "the lattice should run mostly in groups";
  NeighbourList one_by_one = c.list;
  one_by_one.groups.clear();  // no schedule: every receiver on its own
  const Accelerations grouped_a = half_list_accelerations(c.p, c.list);
  const Accelerations single_a = half_list_accelerations(c.p, one_by_one);
  const Accelerations full = accelerations(c.p, true);  // full list, no groups
  double scale = 0.0, viscous_scale = 0.0;
  for (std::size_t i = 0; i < c.p.soil; ++i) {
    scale = std::max(scale, full.internal[i].norm());
    viscous_scale = std::max(viscous_scale, full.viscous[i].norm());
  }
  ASSERT_GT(viscous_scale, 0.0);
  for (std::size_t i = 0; i < c.p.soil; ++i) {
    // The group runs the same pair formula on eight lanes, but adds a partner's terms in entry
    // order rather than receiver order: round-off of a ~20-term sum, relative to the largest.
    EXPECT_LT((grouped_a.internal[i] - single_a.internal[i]).norm(), 1e-13 * scale) << i;
    EXPECT_LT((grouped_a.viscous[i] - single_a.viscous[i]).norm(), 1e-13 * viscous_scale) << i;
    // Against the full list (each pair from both ends): the same round-off.
    EXPECT_LT((grouped_a.internal[i] - full.internal[i]).norm(), 1e-13 * scale) << i;
    EXPECT_LT((grouped_a.viscous[i] - full.viscous[i]).norm(), 1e-13 * viscous_scale) << i;
  }
  // Another artificial-stress exponent (pow per lane instead of f^4 by products): the same.
  const Accelerations grouped_3 = half_list_accelerations(c.p, c.list, 3.0);
  const Accelerations single_3 = half_list_accelerations(c.p, one_by_one, 3.0);
  double change = 0.0;
  for (std::size_t i = 0; i < c.p.soil; ++i) {
    EXPECT_LT((grouped_3.internal[i] - single_3.internal[i]).norm(), 1e-13 * scale) << i;
    change = std::max(change, (grouped_3.internal[i] - grouped_a.internal[i]).norm());
  }
  EXPECT_GT(change, 1e-6 * scale) << "the exponent should matter where stresses are tensile";
}

}  // namespace
}  // namespace slopesph
