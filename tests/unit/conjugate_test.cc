// The energy-conjugate corrected momentum equation (forces.h; Bonet & Lok 1999): for any state the
// internal forces do exactly minus the stress power, sum_i m_i v_i . a_i = -sum_i V_i sigma_i : L_i
// (soil and base terms, L from the same corrected gradients), the pair forces conserve linear and
// angular momentum, and the fast loops give what the textbook reference loop
// (solver/reference_forces.h) gives: on jittered lattices with free surfaces, corners, roller
// walls (mirror ghosts) and the rigid base.
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "solver/boundaries.h"
#include "solver/csph.h"
#include "solver/forces.h"
#include "solver/geometry.h"
#include "solver/kernel.h"
#include "solver/reference_forces.h"
#include "tests/unit/particle_block.h"

namespace slopesph {
namespace {

constexpr double kSpacing = 0.5, kH = 1.2 * kSpacing;  // m

Scenario small_slope(double angle_deg) {
  Scenario s;
  s.geometry.slope = {5.0, degrees_to_radians(angle_deg), 3.0, 3.0, 2.0};
  s.discretization.particle_spacing = kSpacing;
  return s;
}

MomentumParameters elastic_parameters(bool artificial_stress) {
  const CubicSplineKernel w(kH);
  return {kH, 1137.7, 0.0, 0.0, 0.1, artificial_stress, 4.0, w.value(kSpacing)};
}

// A slope on its base with roller walls: soil jittered by up to `jitter` dp, random stresses,
// densities and soil velocities; the base at rest with a stress extrapolated from the soil.
struct Model {
  Particles p;
  NeighbourList list;
  PairCache cache;
  CubicSplineKernel kernel{kH};
};

Model random_model(double angle_deg, double jitter, unsigned seed) {
  Model m;
  const Scenario s = small_slope(angle_deg);
  m.p = build_particles(s);
  Particles& p = m.p;
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t i = 0; i < p.soil; ++i) {
    p.position[i] += jitter * kSpacing * Vec2(u(random), u(random));
    p.velocity[i] = {0.3 * u(random), 0.3 * u(random)};
    p.density[i] *= 1.0 + 0.02 * u(random);
    p.stress[i] = {-2e5 + 1e5 * u(random), -3e5 + 1e5 * u(random), -2e5, 8e4 * u(random)};
    p.artificial_stress[i] = artificial_stress(p.stress[i], p.density[i], 0.3);
  }
  const BoundingBox box = bounding_box(soil_polygon(s.geometry));
  const double radius = m.kernel.support_radius() + 0.2 * kH;
  make_ghosts(p, {box.min.x(), box.max.x()}, radius);
  m.list = find_neighbours(p.position, p.real, radius, 1, p.soil);
  assign_base_stress(p, m.list, m.kernel, Vec2(0.0, -9.81), soil_models(s), 1);
  update_ghosts(p);
  return m;
}

struct Operators {
  std::vector<Eigen::Matrix2d> gradient;  // L of the soil
  std::vector<Vec2> internal, viscous;
  long fallbacks = 0;
};

// The step's order: the CSPH pass (corrections), the ghosts' copies, then the momentum loop.
Operators fast_operators(Model& m, const MomentumParameters& parameters) {
  Operators o;
  compute_pair_cache(m.p, m.list, m.kernel, m.cache, 1);
  o.fallbacks = compute_velocity_gradients(m.p, m.list, m.cache, o.gradient, 1);
  update_ghosts(m.p);
  compute_stress_accelerations(m.p, m.list, m.cache, parameters, o.internal, o.viscous, 1);
  return o;
}

double double_dot(const Stress& s, const Eigen::Matrix2d& L) {
  return s.xx * L(0, 0) + s.xy * (L(0, 1) + L(1, 0)) + s.yy * L(1, 1);
}

// L_b = sum_j V_j (v_j - v_b) (x) g_bj of a base particle (at rest, C_b = I) over its full
// neighbour list.
Eigen::Matrix2d base_gradient(const Model& m, std::size_t b) {
  const Particles& p = m.p;
  Eigen::Matrix2d L = Eigen::Matrix2d::Zero();
  for (std::uint32_t k = m.list.offsets[b]; k < m.list.offsets[b + 1]; ++k) {
    const std::uint32_t j = m.list.indices[k];
    const Vec2 xbj = p.position[b] - p.position[j];
    const double r = xbj.norm();
    if (r >= m.kernel.support_radius()) continue;
    L += p.mass[j] / p.density[j] * (p.velocity[j] - p.velocity[b]) *
         m.kernel.gradient(xbj, r).transpose();
  }
  return L;
}

struct PowerBalance {
  double force_power = 0.0;   // sum_soil m v . a
  double stress_power = 0.0;  // sum V sigma : L, soil and base
  double scale = 0.0;         // sum of |terms|, for the round-off bound
};

PowerBalance power_balance(const Model& m, const Operators& o) {
  const Particles& p = m.p;
  PowerBalance b;
  for (std::size_t i = 0; i < p.soil; ++i) {
    const double force = p.mass[i] * p.velocity[i].dot(o.internal[i]);
    const double stress = p.mass[i] / p.density[i] * double_dot(p.stress[i], o.gradient[i]);
    b.force_power += force;
    b.stress_power += stress;
    b.scale += std::abs(force) + std::abs(stress);
  }
  for (std::size_t k = p.soil; k < p.real; ++k) {
    const double stress = p.mass[k] / p.density[k] * double_dot(p.stress[k], base_gradient(m, k));
    b.stress_power += stress;
    b.scale += std::abs(stress);
  }
  return b;
}

TEST(Conjugate, InternalForcesDoMinusTheStressPowerOnSlopesWithWallsAndBase) {
  // Round-off: each term is a sum of ~40 products; 1e-12 of the summed magnitudes.
  for (double angle : {30.0, 45.0, 70.0}) {
    for (double jitter : {0.0, 0.15}) {
      Model m = random_model(angle, jitter, 7);
      const Operators o = fast_operators(m, elastic_parameters(false));
      const PowerBalance b = power_balance(m, o);
      ASSERT_GT(b.scale, 0.0);
      EXPECT_NEAR(b.force_power, -b.stress_power, 1e-12 * b.scale)
          << angle << " deg, jitter " << jitter;
    }
  }
}

TEST(Conjugate, PlainMomentumWithCorrectedGradientIsNotConjugate) {
  // The former scheme (corrected L, plain sigma / rho^2 in the momentum equation): the identity
  // fails by far more than round-off near the free surfaces, which is what let it gain energy.
  Model m = random_model(45.0, 0.1, 3);
  const Operators corrected = fast_operators(m, elastic_parameters(false));
  for (std::size_t i = 0; i < m.p.real; ++i) m.p.correction[i] = uncorrected();
  update_ghosts(m.p);
  Operators mixed = corrected;
  compute_stress_accelerations(m.p, m.list, m.cache, elastic_parameters(false), mixed.internal,
                               mixed.viscous, 1);
  const PowerBalance b = power_balance(m, mixed);
  EXPECT_GT(std::abs(b.force_power + b.stress_power), 1e-4 * b.scale);
}

// Two soils of different density on one lattice (the lower half 2000, the upper 1610 kg/m^3,
// the mass per particle rho dp^2 of each): a uniform stress has no divergence, so no particle
// two kernel supports inside the block feels a force, at the interface included. The
// volume-weighted sums (forces.h) give zero there to round-off; mass weights did not (a particle
// at the interface felt m_j / rho_j^2 weights that differ across it: 7 % of the overburden).
TEST(Conjugate, UniformStressGivesNoForceAcrossADensityInterface) {
  Model m;
  m.p = testing::particle_block(16, 16, 0.0, 1);
  for (std::size_t i = 0; i < m.p.soil; ++i) {
    const double rho = m.p.position[i].y() < 4.0 ? 2000.0 : 1610.0;
    m.p.density[i] = rho;
    m.p.mass[i] = rho * testing::kBlockSpacing * testing::kBlockSpacing;
    m.p.stress[i] = {-2e5, -3e5, -2e5, 4e4};
  }
  m.list = find_neighbours(m.p.position, m.p.real, 2.0 * kH, 1, m.p.soil);
  const Operators o = fast_operators(m, elastic_parameters(false));
  // Scale: one pair term, |sigma| |g| V / rho ~ 3e5 Pa x 1.9 / m^3 x 0.25 m^2 / 1610 kg/m^3.
  const double scale = 3e5 * 1.9 * 0.25 / 1610.0;
  int interior = 0, at_interface = 0;
  for (std::size_t i = 0; i < m.p.soil; ++i) {
    const Vec2& x = m.p.position[i];
    // Its neighbours' supports inside too: their C are then exact (I), as the closed form assumes.
    const double margin = 4.0 * kH;
    if (x.x() < margin || x.x() > 8.0 - margin || x.y() < margin || x.y() > 8.0 - margin) continue;
    ++interior;
    if (std::abs(x.y() - 4.0) < 2.0 * kH) ++at_interface;
    EXPECT_LT(o.internal[i].norm(), 1e-12 * scale) << "particle at " << x.transpose();
  }
  EXPECT_GT(at_interface, 20);  // the check covers the interface rows
  EXPECT_GT(interior, 30);
}

// A free block (no base, no walls): the pair forces conserve linear momentum always and angular
// momentum because every L_i is exact for linear fields (no fallback on this block).
TEST(Conjugate, FreeBlockConservesLinearAndAngularMomentum) {
  Model m;
  m.p = testing::particle_block(14, 10, 0.2, 5);
  std::mt19937 random(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t i = 0; i < m.p.soil; ++i) {
    m.p.stress[i] = {-2e5 + 1e5 * u(random), -1e5 * u(random), -2e5, 8e4 * u(random)};
    m.p.density[i] *= 1.0 + 0.02 * u(random);
  }
  m.list = find_neighbours(m.p.position, m.p.real, 2.0 * kH, 1, m.p.soil);
  const Operators o = fast_operators(m, elastic_parameters(false));
  ASSERT_EQ(o.fallbacks, 0);
  Vec2 force = Vec2::Zero();
  double torque = 0.0, force_scale = 0.0, torque_scale = 0.0;
  for (std::size_t i = 0; i < m.p.soil; ++i) {
    const Vec2 f = m.p.mass[i] * o.internal[i];
    const Vec2& x = m.p.position[i];
    force += f;
    torque += x.x() * f.y() - x.y() * f.x();
    force_scale += f.norm();
    torque_scale += x.norm() * f.norm();
  }
  // Round-off of sums of ~4000 pair terms: 1e-12 of the summed magnitudes.
  EXPECT_LT(force.norm(), 1e-12 * force_scale);
  EXPECT_LT(std::abs(torque), 1e-12 * torque_scale);
}

double max_difference(const std::vector<GradientCorrection>& a,
                      const std::vector<GradientCorrection>& b, std::size_t n, double& scale) {
  double worst = 0.0;
  scale = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    worst = std::max({worst, std::abs(a[i].xx - b[i].xx), std::abs(a[i].xy - b[i].xy),
                      std::abs(a[i].yy - b[i].yy)});
    scale = std::max({scale, std::abs(b[i].xx), std::abs(b[i].yy)});
  }
  return worst;
}

TEST(Conjugate, FastLoopsGiveWhatTheReferenceLoopGives) {
  // Lattice (regular groups) and jittered (one receiver at a time), with the artificial stress
  // and viscosity on. Tolerance: the fast loops sum in another order and fuse multiply-adds,
  // round-off of ~40-term sums: 1e-12 of the largest value.
  for (double jitter : {0.0, 0.2}) {
    Model m = random_model(45.0, jitter, 11);
    MomentumParameters parameters = elastic_parameters(true);
    parameters.viscosity_alpha = parameters.viscosity_beta = 0.5;
    const Operators fast = fast_operators(m, parameters);
    const ReferenceForces reference = reference_forces(m.p, m.kernel, parameters);
    EXPECT_LT(max_relative_difference(fast.gradient, reference.velocity_gradient), 1e-12);
    EXPECT_LT(max_relative_difference(fast.internal, reference.internal), 1e-12);
    EXPECT_LT(max_relative_difference(fast.viscous, reference.viscous), 1e-12);
    double scale = 0.0;
    const double difference = max_difference(m.p.correction, reference.correction, m.p.size(), scale);
    EXPECT_LT(difference, 1e-12 * scale) << "jitter " << jitter;
  }
}

}  // namespace
}  // namespace slopesph
