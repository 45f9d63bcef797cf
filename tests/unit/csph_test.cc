// Corrective SPH (Chen, Beraun & Carney 1999; seed eqs. 4-5) through the solver's own pair loop
// (compute_velocity_gradients): the corrected gradient reproduces the gradient of any linear field
// to round-off wherever the moment matrix is invertible — interior, free surface, corner, and on
// a disordered cloud — while the plain SPH gradient does not at a free surface; near-isolated
// particles fall back to the plain gradient and are counted.
#include <limits>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "solver/csph.h"
#include "solver/forces.h"
#include "solver/kernel.h"
#include "solver/neighbour_search.h"
#include "solver/particles.h"
#include "tests/unit/particle_block.h"

namespace slopesph {
namespace {

using testing::kBlockH;
using testing::kBlockSpacing;
using testing::particle_block;

// An arbitrary linear velocity field v = A x + b.
Eigen::Matrix2d field_gradient() {
  Eigen::Matrix2d a;
  a << 0.3, -1.2, 0.7, 0.45;  // 1/s
  return a;
}

void impose_linear_field(Particles& p) {
  const Vec2 offset(2.0, -1.0);  // m/s
  for (std::size_t i = 0; i < p.size(); ++i)
    p.velocity[i] = field_gradient() * p.position[i] + offset;
}

struct Gradients {
  std::vector<Eigen::Matrix2d> corrected;
  std::vector<Eigen::Matrix2d> plain;  // sum_j V_j (v_j - v_i) (x) grad_i W_ij, no correction
  long fallbacks;
};

Gradients velocity_gradients(Particles p) {
  const testing::Pairs pairs = testing::pairs_of(p);
  const NeighbourList& list = pairs.list;
  const CubicSplineKernel kernel(testing::kBlockH);
  Gradients g;
  g.fallbacks = compute_velocity_gradients(p, list, pairs.cache, g.corrected, 1);
  g.plain.assign(p.soil, Eigen::Matrix2d::Zero());
  for (std::size_t i = 0; i < p.soil; ++i) {
    for (std::uint32_t k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
      const std::uint32_t j = list.indices[k];
      const Vec2 xij = p.position[i] - p.position[j];
      g.plain[i] += (p.mass[j] / p.density[j]) * (p.velocity[j] - p.velocity[i]) *
                    kernel.gradient(xij, xij.norm()).transpose();
    }
  }
  return g;
}

// Round-off bound for the corrected gradient, 1/s: velocities up to ~15 m/s carry ~3e-15 m/s of
// rounding per difference, divided by a spacing and amplified by |M^-1| <= 4 at a corner: ~1e-13.
constexpr double kRoundOff = 1e-12;

TEST(Csph, LinearFieldExactInInteriorSurfaceAndCorner) {
  const int columns = 20, rows = 12;
  Particles p = particle_block(columns, rows, 0.0, 1);
  impose_linear_field(p);
  const Gradients g = velocity_gradients(p);
  EXPECT_EQ(g.fallbacks, 0);  // the corner keeps det M ~ 0.25, above the fallback threshold
  const std::size_t interior = 6 * columns + 10;
  const std::size_t surface = (rows - 1) * columns + 10;  // top row, middle
  const std::size_t corner = rows * columns - 1;          // top right
  for (std::size_t i : {interior, surface, corner})
    EXPECT_LT((g.corrected[i] - field_gradient()).norm(), kRoundOff) << "particle " << i;
  for (std::size_t i = 0; i < p.soil; ++i)
    EXPECT_LT((g.corrected[i] - field_gradient()).norm(), kRoundOff) << "particle " << i;
}

TEST(Csph, LinearFieldExactOnADisorderedCloud) {
  // The correction needs no lattice: any neighbourhood with an invertible moment matrix.
  Particles p = particle_block(16, 16, 0.25, 4);
  impose_linear_field(p);
  const Gradients g = velocity_gradients(p);
  for (std::size_t i = 0; i < p.soil; ++i)
    EXPECT_LT((g.corrected[i] - field_gradient()).norm(), kRoundOff) << "particle " << i;
}

TEST(Csph, PlainGradientFailsAtTheFreeSurface) {
  const int columns = 20, rows = 12;
  Particles p = particle_block(columns, rows, 0.0, 1);
  impose_linear_field(p);
  const Gradients g = velocity_gradients(p);
  const double size = field_gradient().norm();
  const std::size_t interior = 6 * columns + 10;
  const std::size_t surface = (rows - 1) * columns + 10;
  const std::size_t corner = rows * columns - 1;
  // Interior: with full support the plain gradient is only a discretisation error off (the
  // lattice sum of V x (x) grad W is I to a few percent at h = 1.2 dp).
  EXPECT_LT((g.plain[interior] - field_gradient()).norm(), 0.05 * size);
  // Free surface and corner: half (a quarter) of the support is missing, so the plain gradient
  // misses a large part of the normal derivative: more than 20 % of |A|.
  EXPECT_GT((g.plain[surface] - field_gradient()).norm(), 0.2 * size);
  EXPECT_GT((g.plain[corner] - field_gradient()).norm(), 0.2 * size);
}

TEST(Csph, FallbackNearIsolatedParticles) {
  // A 10 x 10 block plus an isolated pair and a lone particle far away. The pair's moment matrix
  // is rank one (all separations on one line), the lone particle's is zero: three fallbacks, each
  // using the plain (uncorrected) gradient.
  Particles p = particle_block(10, 10, 0.0, 1);
  testing::add_particles(p, {{40.0, 40.0}, {40.0 + kBlockSpacing, 40.0}, {-30.0, 5.0}});
  impose_linear_field(p);
  const Gradients g = velocity_gradients(p);
  EXPECT_EQ(g.fallbacks, 3);
  for (std::size_t i = 100; i < 103; ++i) {
    EXPECT_TRUE(g.corrected[i].allFinite());
    // Identity correction: the plain sum. The test's sum uses CubicSplineKernel::gradient, the
    // solver its branch-free spline (with fused multiply-adds), so they agree to round-off.
    EXPECT_LT((g.corrected[i] - g.plain[i]).norm(), kRoundOff) << "particle " << i;
  }
  EXPECT_EQ(g.corrected[102], Eigen::Matrix2d::Zero());  // no neighbours, no gradient
}

TEST(Csph, CorrectionThresholdAndNonFiniteMoments) {
  const CsphCorrection full = csph_correction(Eigen::Matrix2d::Identity());
  EXPECT_FALSE(full.fallback);
  EXPECT_EQ(full.inverse, Eigen::Matrix2d::Identity());
  Eigen::Matrix2d corner;
  corner << 0.5, 0.0, 0.0, 0.5;  // det 0.25: invertible, inverse 2 I
  const CsphCorrection c = csph_correction(corner);
  EXPECT_FALSE(c.fallback);
  EXPECT_LT((c.inverse - 2.0 * Eigen::Matrix2d::Identity()).norm(), 1e-15);  // exact in binary
  Eigen::Matrix2d thin;
  thin << 1.0, 0.0, 0.0, 0.5 * kCsphMinDeterminant;  // det below the threshold
  EXPECT_TRUE(csph_correction(thin).fallback);
  EXPECT_EQ(csph_correction(thin).inverse, Eigen::Matrix2d::Identity());
  Eigen::Matrix2d broken = Eigen::Matrix2d::Identity();
  broken(0, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(csph_correction(broken).fallback);
}

TEST(Csph, ShepardAverageReproducesConstantsAndFallsBack) {
  // Seed eq. 4 at a free-surface particle: sum V_j c W_ij / sum V_j W_ij = c for any truncated
  // support; the weights below are W at the top-row neighbours, unequal on purpose.
  const CubicSplineKernel w(kBlockH);
  const double volume = kBlockSpacing * kBlockSpacing;
  double weights = 0.0;
  Stress weighted;
  const Stress constant{-1.0e5, -2.0e5, -1.5e5, 3.0e4};
  for (double r :
       {0.0, kBlockSpacing, kBlockSpacing, 2.0 * kBlockSpacing, std::sqrt(2.0) * kBlockSpacing}) {
    weights += volume * w.value(r);
    weighted = weighted + (volume * w.value(r)) * constant;
  }
  const Stress average = shepard_average(weighted, weights, Stress{});
  // Tolerance: relative round-off of five products and one division.
  EXPECT_NEAR(average.xx, constant.xx, 1e-15 * 2e5 * 10);
  EXPECT_NEAR(average.yy, constant.yy, 1e-15 * 2e5 * 10);
  EXPECT_NEAR(average.zz, constant.zz, 1e-15 * 2e5 * 10);
  EXPECT_NEAR(average.xy, constant.xy, 1e-15 * 2e5 * 10);
  const Stress lone = shepard_average(Stress{}, 0.0, constant);  // no neighbours: keep fallback
  EXPECT_EQ(lone.xx, constant.xx);
}

}  // namespace
}  // namespace slopesph
