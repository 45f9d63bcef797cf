// The eight-particle stress update (solver/stress_update.h) against the same step written one
// particle at a time with the scalar functions it must reproduce: corrected_gradient (seed eq. 5),
// continuity, jaumann_rotation, hooke_increment, MohrCoulomb::return_map (seed eq. 17) and
// artificial_stress (Gray et al. 2001). Those functions carry the closed-form tests
// (kinematics_test, mohr_coulomb_test, csph_test, forces_test); this test pins the vector form to
// them, on a state where every branch of the update occurs.
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "solver/csph.h"
#include "solver/forces.h"
#include "solver/internal/pair_scratch.h"
#include "solver/kinematics.h"
#include "solver/stress_update.h"

namespace slopesph {
namespace {

constexpr std::size_t kParticles = 37;  // four groups of eight and a tail of five
constexpr double kDt = 1e-4;            // s
constexpr std::size_t kFallback = 5, kNotFinite = 11;

const ElasticConstants kElastic{3.8e7, 5.7e7, 8.23e7, 1.33e8};  // G, lambda, K, M in Pa (nu 0.3)
constexpr double kDegree = M_PI / 180.0;
const MohrCoulomb kMaterial(kElastic, {1e4, 35.0 * kDegree}, {0.0, 25.0 * kDegree}, 0.0);
// With a tension cut-off the tensile particles exceed (1.5 kPa) and a softening over 2e-3 that
// the random plastic histories (0 to 2e-3) sit inside.
const MohrCoulomb kSoftening(kElastic, {1e4, 35.0 * kDegree}, {0.0, 25.0 * kDegree}, 0.0,
                             {1.5e3, 2e-3});
// A second, stiffer and weaker soil (nu 0.25), for groups that straddle a layer boundary.
const ElasticConstants kStiff{8e7, 8e7, 1.333e8, 2.4e8};
const MohrCoulomb kWeak(kStiff, {4e3, 20.0 * kDegree}, {1e3, 15.0 * kDegree}, 0.0);

const std::vector<SoilModel> kSoils{{kElastic, kMaterial, 0.0, 0.0}};
const std::vector<SoilModel> kSofteningSoils{{kElastic, kSoftening, 0.0, 0.0}};
const std::vector<SoilModel> kTwoSoils{{kElastic, kMaterial, 0.0, 0.0},
                                       {kStiff, kWeak, 0.0, 0.0}};
const std::vector<MaterialIndex> kOneSoil(kParticles, 0);
// Group 0 all the first soil, group 1 all the second, groups 2-3 mixed, the tail mixed.
const std::vector<MaterialIndex> kLayered = [] {
  std::vector<MaterialIndex> m(kParticles, 0);
  for (std::size_t i = 8; i < 16; ++i) m[i] = 1;
  for (std::size_t i = 16; i < kParticles; ++i) m[i] = i % 3 == 0 ? 1 : 0;
  return m;
}();

struct State {
  Particles p;
  PairScratch scratch;
  MomentumColumns columns;
  std::vector<double> plastic_work;
};

// Compressive stresses about 1e5 Pa with shear up to 8e4 Pa (inside both surfaces, between them,
// outside both), a few tensile ones (artificial stress), 30 % already failed; moment matrices
// near the identity, one near-singular (fallback), one raw gradient NaN (non-finite trial).
State random_state() {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  State s;
  Particles& p = s.p;
  p.soil = p.real = kParticles;
  resize_particles(p, kParticles);
  s.plastic_work.resize(kParticles);
  s.scratch.sums.resize(kParticles);
  size_momentum_columns(p, s.columns);
  for (std::size_t i = 0; i < kParticles; ++i) {
    p.density[i] = 2000.0 + 50.0 * u(rng);
    p.mass[i] = 0.25 * p.density[i];
    const bool tensile = i % 9 == 4;  // inside the peak surface, which has a tensile strength
    const double mean = tensile ? 1e3 : -1e5 + 2e4 * u(rng);
    const double spread = tensile ? 2e3 : 1e4, shear = tensile ? 5e2 : 8e4;
    p.stress[i] = {mean + spread * u(rng), mean + spread * u(rng), mean, shear * u(rng)};
    p.plastic_strain[i] = 1e-3 * (1.0 + u(rng));
    p.plastic_history[i] = i % 3 == 0 ? 0.0 : p.plastic_strain[i];
    const bool failed = u(rng) < -0.4;
    p.failed[i] = failed && !tensile ? 1 : 0;
    s.plastic_work[i] = 10.0 * (1.0 + u(rng));
    double* sums = reinterpret_cast<double*>(&s.scratch.sums.line[i]);
    const double m = i == kFallback ? 1e-3 : 1.0;
    sums[0] = m * (1.0 + 0.1 * u(rng));
    sums[1] = m * 0.05 * u(rng);
    sums[2] = m * (1.0 + 0.1 * u(rng));
    for (int k = 3; k < 7; ++k) sums[k] = 0.2 * u(rng);  // 1/s: strain increments ~2e-5
    if (i == kNotFinite) sums[4] = std::nan("");
    // The loop's sums are volume weighted (csph.cc): M and the raw gradient as they stand.
  }
  return s;
}

// The update one particle at a time, as the solver's step wrote it before the vector form.
struct Reference {
  long fallbacks = 0, yielded = 0, newly_failed = 0;
};
Reference reference_update(State& s, const StressModel& model) {
  Reference r;
  Particles& p = s.p;
  for (std::size_t i = 0; i < kParticles; ++i) {
    Eigen::Matrix2d L;
    const CsphCorrection correction = corrected_gradient(s.scratch, i, L);
    p.correction[i] = gradient_correction(correction);
    r.fallbacks += correction.fallback ? 1 : 0;
    p.density[i] *= std::max(0.5, 1.0 - L.trace() * kDt);
    const Stress rotated = p.stress[i] + jaumann_rotation(p.stress[i], spin(L), kDt);
    const SoilModel& soil = model.soils[model.material[i]];
    const Stress trial = rotated + hooke_increment(soil.elastic, strain_increment(L, kDt));
    const std::uint8_t was_failed = p.failed[i];
    const PlasticReturn back = soil.strength.return_map(trial, p.failed[i], p.plastic_history[i]);
    r.yielded += back.yielded ? 1 : 0;
    r.newly_failed += p.failed[i] != was_failed ? 1 : 0;
    p.stress[i] = back.stress;
    p.plastic_strain[i] += back.plastic_shear;
    s.plastic_work[i] += back.plastic_work * p.mass[i] / p.density[i];
    p.artificial_stress[i] = artificial_stress(back.stress, p.density[i], 0.3);
  }
  return r;
}

const StressModel kModel{kSoils, kOneSoil, 0.3};
const StressModel kSofteningModel{kSofteningSoils, kOneSoil, 0.3};
const StressModel kLayeredModel{kTwoSoils, kLayered, 0.3};

// Equal within `tolerance`, or both NaN (the non-finite particle passes through).
void expect_close(double a, double b, double tolerance, std::size_t i) {
  if (std::isnan(a) && std::isnan(b)) return;
  EXPECT_NEAR(a, b, tolerance) << "particle " << i;
}

void expect_eight_at_a_time_as_one_at_a_time(const StressModel& model) {
  State expected = random_state(), actual = random_state();
  const Reference r = reference_update(expected, model);
  // The state must hold every branch, or the comparison below would not cover it.
  EXPECT_EQ(r.fallbacks, 1);
  EXPECT_GE(r.yielded, 3);
  EXPECT_GE(r.newly_failed, 1);
  EXPECT_LT(r.yielded, static_cast<long>(kParticles) - 10);

  const long fallbacks =
      update_stresses(actual.p, actual.scratch, actual.columns, model, kDt, 0, kParticles, actual.plastic_work);
  EXPECT_EQ(fallbacks, r.fallbacks);
  // The same formulas in another association (M^-1 as products with 1/det; fused multiply-adds
  // where the compiler contracts differently for vectors): a few ulps of 1e5 Pa (1.5e-11 Pa each),
  // so 1e-13 of the stress scale. Densities likewise, 1e-13 of 2000 kg/m^3.
  const double stress_tolerance = 1e-8,
               artificial_tolerance = 1e-13 * 0.3 * 1e4 / (2000.0 * 2000.0);
  for (std::size_t i = 0; i < kParticles; ++i) {
    const Particles &a = actual.p, &e = expected.p;
    EXPECT_EQ(a.failed[i], e.failed[i]) << "particle " << i;
    expect_close(a.density[i], e.density[i], 2e-10, i);
    expect_close(a.stress[i].xx, e.stress[i].xx, stress_tolerance, i);
    expect_close(a.stress[i].yy, e.stress[i].yy, stress_tolerance, i);
    expect_close(a.stress[i].zz, e.stress[i].zz, stress_tolerance, i);
    expect_close(a.stress[i].xy, e.stress[i].xy, stress_tolerance, i);
    expect_close(a.artificial_stress[i].xx, e.artificial_stress[i].xx, artificial_tolerance, i);
    expect_close(a.artificial_stress[i].yy, e.artificial_stress[i].yy, artificial_tolerance, i);
    expect_close(a.artificial_stress[i].xy, e.artificial_stress[i].xy, artificial_tolerance, i);
    expect_close(a.plastic_strain[i], e.plastic_strain[i], 1e-16, i);          // strains ~1e-3
    expect_close(a.plastic_history[i], e.plastic_history[i], 1e-16, i);
    expect_close(actual.plastic_work[i], expected.plastic_work[i], 1e-12, i);  // J/m ~10
  }
  EXPECT_TRUE(std::isnan(actual.p.stress[kNotFinite].xy));

  // The corrections (C = M^-1, 1e-13 relative: the inverse's association) and the momentum
  // columns: rho, V = m / rho, T = sigma C and the tensile flag of what was just written.
  const MomentumColumns& c = actual.columns;
  long tensile = 0;
  for (std::size_t i = 0; i < kParticles; ++i) {
    const GradientCorrection &C = actual.p.correction[i], &C_expected = expected.p.correction[i];
    const double c_scale = 1e-13;
    expect_close(C.xx, C_expected.xx, c_scale, i);
    expect_close(C.xy, C_expected.xy, c_scale, i);
    expect_close(C.yy, C_expected.yy, c_scale, i);
    const double rho = actual.p.density[i];
    const Stress& sigma = actual.p.stress[i];
    const Stress& R = actual.p.artificial_stress[i];
    EXPECT_EQ(c.density[i], rho);
    EXPECT_EQ(c.volume[i], actual.p.mass[i] / rho);  // the same division
    // sigma C: a few roundings of products of 1e5 Pa and ~1 (1e-15 * 1e5 each).
    const double s_tolerance = 4e-15 * 1e5;
    expect_close(c.sxx[i], sigma.xx * C.xx + sigma.xy * C.xy, s_tolerance, i);
    expect_close(c.sxy[i], sigma.xx * C.xy + sigma.xy * C.yy, s_tolerance, i);
    expect_close(c.syx[i], sigma.xy * C.xx + sigma.yy * C.xy, s_tolerance, i);
    expect_close(c.syy[i], sigma.xy * C.xy + sigma.yy * C.yy, s_tolerance, i);
    EXPECT_EQ(c.tensile[i] != 0, R.xx != 0.0 || R.xy != 0.0 || R.yy != 0.0) << i;
    tensile += c.tensile[i];
  }
  EXPECT_GE(tensile, 3);  // the tensile particles (and NaN's, which compare unequal to 0)
}

TEST(StressUpdate, EightAtATimeGivesWhatOneAtATimeGives) {
  expect_eight_at_a_time_as_one_at_a_time(kModel);
}

// The cut-off and the softening route particles to the scalar return where the vector check
// cannot decide (above the cut-off, part-way through softening): the same result.
TEST(StressUpdate, EightAtATimeGivesWhatOneAtATimeGivesWithCutOffAndSoftening) {
  expect_eight_at_a_time_as_one_at_a_time(kSofteningModel);
}

// Groups of one soil take the lanes with that soil's constants, mixed groups go one particle at a
// time: each particle's result is that of its own soil.
TEST(StressUpdate, EachParticleTakesItsOwnSoilInUniformAndMixedGroups) {
  expect_eight_at_a_time_as_one_at_a_time(kLayeredModel);
  // The second soil must change the answer, or the check above could not tell the soils apart.
  State one = random_state(), two = random_state();
  update_stresses(one.p, one.scratch, one.columns, kModel, kDt, 0, kParticles, one.plastic_work);
  update_stresses(two.p, two.scratch, two.columns, kLayeredModel, kDt, 0, kParticles,
                  two.plastic_work);
  for (std::size_t i : {9ul, 18ul, 36ul})  // second soil: in group 1, a mixed group, the tail
    EXPECT_GT(std::abs(one.p.stress[i].xx - two.p.stress[i].xx), 1.0) << "particle " << i;
}

// A thread's part starts at a multiple of the group size: any such split gives bitwise the
// result of one call over all particles.
TEST(StressUpdate, SplitAtGroupBoundariesChangesNoBit) {
  State whole = random_state(), parts = random_state();
  update_stresses(whole.p, whole.scratch, whole.columns, kModel, kDt, 0, kParticles, whole.plastic_work);
  update_stresses(parts.p, parts.scratch, parts.columns, kModel, kDt, 0, 2 * kStressGroup, parts.plastic_work);
  update_stresses(parts.p, parts.scratch, parts.columns, kModel, kDt, 2 * kStressGroup, kParticles,
                  parts.plastic_work);
  const auto bytes = kParticles * sizeof(Stress);
  EXPECT_EQ(std::memcmp(whole.p.stress.data(), parts.p.stress.data(), bytes), 0);
  EXPECT_EQ(std::memcmp(whole.p.artificial_stress.data(), parts.p.artificial_stress.data(), bytes),
            0);
  EXPECT_EQ(
      std::memcmp(whole.p.density.data(), parts.p.density.data(), kParticles * sizeof(double)), 0);
  EXPECT_EQ(whole.p.failed, parts.p.failed);
  EXPECT_EQ(whole.plastic_work, parts.plastic_work);
}

}  // namespace
}  // namespace slopesph
