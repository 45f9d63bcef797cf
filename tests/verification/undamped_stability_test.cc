// Deliverable 2 of the solver issue: stable with no damping at all. An explicit scheme whose
// operator is energy-conjugate (forces.h) and whose base stores the work done on it
// (boundaries.h) creates no energy, so a slope left alone after gravity loading, with Rayleigh
// damping off and nothing else dissipating, must stay at rest: it rings at the level of the small
// out-of-balance left by gravity loading and never grows. Before the conjugate form a growing mode
// next to the base made the undamped elastic seed slope at 2 m blow up at 12.45 s.
//
// Coarse spacing (2 m) and 10 s at 0 gal after the seed's 5 s of gravity loading keep the file to
// about a minute on 2 threads; the 30 s runs at 2, 1 and 0.5 m are examples/stability/ and their
// figures are in docs/validation.md ("Stability with no damping").
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "solver/geometry.h"
#include "solver/simulation_impl.h"
#include "tests/verification/column.h"

namespace slopesph::testing {
namespace {

constexpr double kSpacing = 2.0;        // m
constexpr double kRestDuration = 10.0;  // s at 0 gal after the 5 s gravity loading
// The criteria. The ratio 10: after loading the velocities are reset and the loading
// damping stops, and the soil rings about the geostatic state with the energy of its small
// out-of-balance, of the order of the kinetic energy at the end of loading (measured here 0.4 to
// 5.3 K_load, the most on the 20 m slopes, whose loading settles best: their K_load is 1e-5 J/m
// against 1e-2 J/m for the seed slope); a growing mode passes 10 K_load within seconds once it
// starts and then grows by orders of magnitude (before the conjugate operator: 12.45 s to
// blow-up). 1 cm: elastic ringing moves the soil by about 1e-4 m, sliding by metres.
constexpr double kKineticRatio = 10.0;
constexpr double kRestDisplacement = 0.01;  // m

// The kinetic energy of every sample (solver/observer.h Energies) and the largest |u| of any soil
// particle at the samples, read from the simulation the observer belongs to.
class RestRecorder : public Observer {
 public:
  explicit RestRecorder(const SimulationImpl& sim) : sim_(sim) {}
  void on_sample(const Sample& sample) override {
    time.push_back(sample.time);
    kinetic.push_back(sample.energies.kinetic);
    const Particles& p = sim_.particles();
    if (time.size() == 1)
      failed_after_loading.assign(p.failed.begin(), p.failed.begin() + static_cast<long>(p.soil));
    for (std::size_t i = 0; i < p.soil; ++i)
      max_displacement = std::max(max_displacement, p.displacement[i].norm());
  }
  std::vector<double> time, kinetic;               // s since the end of loading, J/m
  double max_displacement = 0.0;                   // m
  std::vector<std::uint8_t> failed_after_loading;  // on residual strength when the rest began

 private:
  const SimulationImpl& sim_;
};

struct RestRun {
  double loading_kinetic = 0.0;   // J/m, K at the end of gravity loading (before the reset)
  double max_kinetic = 0.0;       // J/m over the samples
  double max_kinetic_time = 0.0;  // s
  double early_max = 0.0, late_max = 0.0;  // J/m, largest K in the first and the second half
  double max_displacement = 0.0;           // m, over the samples
  std::vector<Vec2> yielded;          // soil particles with plastic strain or on residual strength
  std::size_t failed_in_loading = 0;  // of them: on residual strength when the rest began
  std::size_t failed_at_rest = 0;     // of them: reached residual strength during the rest
  double max_plastic_strain = 0.0;    // accumulated during the rest, -
  std::size_t samples = 0;
};

enum class Soil { elastic, seed };

// `geometry` after the seed's gravity loading, then kRestDuration at 0 gal. No damping block
// (Rayleigh off). elastic: strength out of reach and no artificial viscosity, so nothing
// dissipates after loading; seed: Table 1 soil with the default viscosity (alpha 0.01,
// beta 0.001).
Scenario at_rest(const Geometry& geometry, Soil soil) {
  Scenario s;
  s.geometry = geometry;
  s.discretization.particle_spacing = kSpacing;
  s.ground_motion.type = GroundMotion::Type::none;
  s.ground_motion.duration = kRestDuration;
  s.damping = {0.0, 0.0};
  s.output.frame_interval = 2.0 * kRestDuration;  // frames are not looked at
  if (soil == Soil::elastic) make_elastic_and_inviscid(s);
  return s;
}

RestRun leave_alone(const std::string& name, const Scenario& s) {
  SimulationImpl sim(s, {2});
  RestRecorder recorder(sim);
  const Summary summary = sim.run(recorder, CancelToken{});
  RestRun r;
  r.loading_kinetic = summary.gravity.kinetic_energy;
  r.samples = recorder.kinetic.size();
  for (std::size_t k = 0; k < r.samples; ++k) {
    const double e = recorder.kinetic[k];
    if (e > r.max_kinetic) r.max_kinetic = e, r.max_kinetic_time = recorder.time[k];
    double& half = recorder.time[k] < 0.5 * kRestDuration ? r.early_max : r.late_max;
    half = std::max(half, e);
  }
  r.max_displacement = std::max(recorder.max_displacement, summary.max_displacement);
  const Particles& p = sim.particles();
  for (std::size_t i = 0; i < p.soil; ++i) {
    if (p.plastic_strain[i] > 0.0 || p.failed[i]) r.yielded.push_back(p.position[i]);
    if (recorder.failed_after_loading[i]) ++r.failed_in_loading;
    if (p.failed[i] && !recorder.failed_after_loading[i]) ++r.failed_at_rest;
    r.max_plastic_strain = std::max(r.max_plastic_strain, p.plastic_strain[i]);
  }
  // The summary's count of the loading's plastic zone is the one the recorder took at the rest's
  // start (the 60 deg slope's 10, the seed slope's 2).
  EXPECT_EQ(summary.gravity.yielded_particles, static_cast<long>(r.failed_in_loading)) << name;
  std::printf(
      "[validation] at rest, no damping, %s: %zu soil particles, K_load %.3g J/m, max K %.3g "
      "J/m (%.2f K_load) at %.2f s, max K first / second half %.3g / %.3g J/m, max |u| %.2e m, "
      "yielded %zu (%zu of them already during gravity loading)\n",
      name.c_str(), p.soil, r.loading_kinetic, r.max_kinetic, r.max_kinetic / r.loading_kinetic,
      r.max_kinetic_time, r.early_max, r.late_max, r.max_displacement, r.yielded.size(),
      r.failed_in_loading);
  for (std::size_t i = 0; i < p.soil; ++i)
    if (p.plastic_strain[i] > 0.0 || p.failed[i])
      std::printf("[validation]   yielded at (%.2f, %.2f) m: plastic strain at rest %.2e, %s\n",
                  p.position[i].x(), p.position[i].y(), p.plastic_strain[i],
                  recorder.failed_after_loading[i] ? "failed during loading"
                  : p.failed[i]                    ? "failed at rest"
                                                   : "at peak strength");
  return r;
}

void expect_at_rest(const RestRun& r) {
  ASSERT_GT(r.samples, 900u) << "every 0.01 s sample of the 10 s is recorded";
  ASSERT_GT(r.loading_kinetic, 0.0);
  EXPECT_LE(r.max_kinetic, kKineticRatio * r.loading_kinetic);
  EXPECT_LT(r.max_displacement, kRestDisplacement);
  // No growth within the window: a mode that grows slowly enough to stay under 10 K_load for 10 s
  // still shows as a second half well above the first. 3: the ringing exchanges energy between
  // modes, so the two halves' maxima differ by a factor of order one (measured: see the output).
  EXPECT_LE(r.late_max, 3.0 * r.early_max);
}

// Slopes 20 m high (half the seed's) where the seed size is not the point: a quarter to a third of
// the particles, the same lattice, base, walls and corners.
Geometry slope(double height, double angle_deg, double platform, double foundation) {
  Geometry g;
  g.slope = {height, degrees_to_radians(angle_deg), platform, platform, foundation};
  return g;
}

// A face that kinks at (36, 16) m: 26.6 deg below (the toe at (16, 6)), 63.4 deg above.
Geometry kinked_polygon() {
  Geometry g;
  g.type = Geometry::Type::polygon;
  g.vertices = {{0, 0}, {57, 0}, {57, 26}, {41, 26}, {36, 16}, {16, 6}, {0, 6}};
  return g;
}

TEST(UndampedStability, ElasticSeedSlopeStaysAtRest) {
  expect_at_rest(leave_alone("seed slope, elastic", at_rest(Geometry{}, Soil::elastic)));
}

TEST(UndampedStability, ElasticThirtyDegreeSlopeStaysAtRest) {
  expect_at_rest(
      leave_alone("30 deg, 20 m, elastic", at_rest(slope(20.0, 30.0, 16.0, 6.0), Soil::elastic)));
}

TEST(UndampedStability, ElasticSixtyDegreeSlopeStaysAtRest) {
  expect_at_rest(
      leave_alone("60 deg, 20 m, elastic", at_rest(slope(20.0, 60.0, 16.0, 6.0), Soil::elastic)));
}

TEST(UndampedStability, ElasticKinkedPolygonStaysAtRest) {
  expect_at_rest(
      leave_alone("kinked polygon, 20 m, elastic", at_rest(kinked_polygon(), Soil::elastic)));
}

// Layered ground: a soft layer (E 1e8 Pa against the seed's 3.89e8, lighter too: 1500 against
// 1610 kg/m^3) from 6 to 9 m, which outcrops on the toe platform and the face and meets both
// walls. Where a stiffness contrast met a free face or a wall, a base stress that followed the
// soil's at once pumped a growing mode through gravity loading (this case: 0.55 m of displacement
// and kinetic energy 2.5e7 J/m after 15 s); the relaxed base of gravity loading
// (relax_base_stress, boundaries.h) holds it at rest like the uniform slopes.
TEST(UndampedStability, ElasticLayeredSlopeStaysAtRest) {
  Scenario s = at_rest(Geometry{}, Soil::elastic);
  Material soft = s.materials[0];
  soft.name = "soft";
  soft.youngs_modulus = 1.0e8;
  soft.density = 1500.0;
  s.materials.push_back(soft);
  MaterialZone layer;
  layer.material = 1;
  layer.bottom = 6.0;
  layer.top = 9.0;
  s.material_zones = {layer};
  expect_at_rest(leave_alone("seed slope, soft layer 6-9 m, elastic", s));
}

// Bishop FS 1.57 under gravity for the seed slope: no mechanism. The elastic stress concentrates
// at the re-entrant toe corner, where the particles next to it may reach the failure line
// (measured: 2, at (29, 9) and (31, 9) m, both already during gravity loading, creeping by
// plastic strains of 1e-7 at rest); any yield farther than one kernel support
// (2h = 2.4 dp = 4.8 m) from the corner would be the scheme, not the soil.
void expect_yield_only_at_the_toe(const RestRun& r, const Geometry& geometry) {
  const Vec2 toe = landmarks(geometry).toe;
  const double support = 2.0 * 1.2 * kSpacing;
  EXPECT_LE(r.yielded.size(), 4u);
  for (const Vec2& x : r.yielded)
    EXPECT_LT((x - toe).norm(), support) << "yielded at (" << x.x() << ", " << x.y() << ") m";
}

TEST(UndampedStability, SeedSoilYieldsOnlyAtTheToeCorner) {
  const RestRun r =
      leave_alone("seed slope, seed soil, default viscosity", at_rest(Geometry{}, Soil::seed));
  expect_at_rest(r);
  expect_yield_only_at_the_toe(r, Geometry{});
}

TEST(UndampedStability, SeedSoilSixtyDegreeSlopeYieldsNoFurtherAtRest) {
  // The seed's 40 m at 60 deg: Taylor's N_s = 5.24 at phi = 0 gives H_c = 5.24 c / gamma = 47.6 m
  // for the seed soil (more with phi = 5.9 deg), so it stands, but its toe concentrates more
  // stress than the seed's 45 deg. The "no yield away from the toe corner" does NOT hold
  // here: gravity loading leaves 10 particles on residual strength along the toe level, from
  // (29, 9) to (43, 9) m (6.5 dp into the slope) and at (31, 11) and (37, 13) m; the same 10 after
  // 5, 10 or 20 s of loading, so it is the geostatic state of this soil, not the loading's
  // overshoot. What the undamped stage must not do is add to it: no particle newly fails at rest,
  // and the ones on the failure line creep by less than a tenth of the elastic shear strain at
  // peak cohesion, c / G = 1.1e-3 (measured 3.4e-5).
  const Geometry g = slope(40.0, 60.0, 30.0, 10.0);
  const RestRun r =
      leave_alone("60 deg, 40 m, seed soil, default viscosity", at_rest(g, Soil::seed));
  expect_at_rest(r);
  EXPECT_EQ(r.failed_at_rest, 0u);
  EXPECT_LT(r.max_plastic_strain, 1e-4);
  EXPECT_LE(r.yielded.size(), 12u) << "the 10 of gravity loading";
}

}  // namespace
}  // namespace slopesph::testing
