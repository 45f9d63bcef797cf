// Part 3 of the solver issue: the seed's default slope (seed Figure 2, Table 1 soil) at 2 m
// spacing, shaken at 1.2 Hz. Checks what the seed reports (Figures 5-6) and validation.md section 9
// predicts: the slope stands under gravity alone (Bishop FS 1.57); 400, 500 and 600 gal all exceed
// the yield coefficient k_y = 0.33, so permanent displacement grows with amplitude; plastic strain
// starts at the toe ("failure line appeared from the bottom of the slope") and grows into a slip
// line.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "solver/damping.h"
#include "solver/geometry.h"
#include "solver/simulation_impl.h"

namespace slopesph::testing {
namespace {

// Remembers where the first particles reached residual strength, and the largest kinetic energy
// of the soil over the samples of the shaking.
class FirstFailure : public Observer {
 public:
  void on_sample(const Sample& sample) override {
    max_kinetic_ = std::max(max_kinetic_, sample.energies.kinetic);
  }
  void on_frame(const FrameView& frame) override {
    if (found_) return;
    for (std::size_t i = 0; i < frame.failed->size(); ++i) {
      if (!(*frame.failed)[i]) continue;
      found_ = true;
      where_ = (*frame.position)[i];
      time_ = frame.time;
      return;
    }
  }
  bool found() const { return found_; }
  Vec2 where() const { return where_; }
  double time() const { return time_; }
  double max_kinetic() const { return max_kinetic_; }  // J/m

 private:
  double max_kinetic_ = 0.0;
  bool found_ = false;
  Vec2 where_ = Vec2::Zero();
  double time_ = 0.0;
};

struct SlopeRun {
  Summary summary;
  FirstFailure first_failure;
};

// The seed slope with the seed's gravity loading (5 s) and `shaking_s` of 1.2 Hz sine at
// `amplitude_gal` (2 s ramps), with `damping` during shaking (the seed's 5 % Rayleigh damping at
// 1 and 10 Hz unless told otherwise). Shaking is 10 s instead of the seed's 20 s to keep CI short;
// docs/validation.md lists the 20 s figures.
SlopeRun shake_seed_slope(double amplitude_gal, double shaking_s,
                          const RayleighDamping& damping = rayleigh_from_ratio(0.05, 1.0, 10.0)) {
  Scenario s;
  s.discretization.particle_spacing = 2.0;
  s.ground_motion.type = GroundMotion::Type::sine;
  s.ground_motion.amplitude = amplitude_gal * kGal;
  s.ground_motion.duration = shaking_s;
  s.damping = damping;
  s.output.frame_interval = 0.05;  // fine enough to see where failure starts
  s.output.monitors = {{"crest", {72.0, 50.0}}};
  SimulationImpl sim(s, {1});  // ctest runs tests side by side: one core each
  SlopeRun run;
  run.summary = sim.run(run.first_failure, CancelToken{});
  const Summary& r = run.summary;
  // With stiffness-proportional damping the shaking stepped at the damped limit of the
  // operator's measured highest frequency (0.56 of the lattice bound on this slope,
  // docs/performance.md), not of the bound itself; without it nothing is measured (0).
  if (damping.beta > 0.0) {
    EXPECT_GT(r.highest_frequency, 0.4 * max_lattice_frequency(s));
    EXPECT_LT(r.highest_frequency, max_lattice_frequency(s));
  } else {
    EXPECT_EQ(r.highest_frequency, 0.0);
  }
  std::printf(
      "[regression] %g gal, %g s: crest u = (%.3f, %.3f) m, max |u| %.3f m, displaced "
      "area %.0f m2, run-out %.2f m, slip surface %d, failed %ld\n",
      amplitude_gal, shaking_s, r.crest_displacement_x, r.crest_displacement_y, r.max_displacement,
      r.displaced_area, r.runout_distance, r.slip_surface_formed, r.failed_particles);
  return run;
}

TEST(SeedSlope, StandsUnderGravityAlone) {
  // Zero-amplitude shaking: 4 s more under gravity with no damping at all once the loading
  // damping stops (Rayleigh off, only the default artificial viscosity). With Rayleigh damping on
  // it passed only because of the damping (the solver issue: the non-conservative operator drove
  // a growing mode without it); the energy-conjugate operator stands without it
  // (tests/verification/undamped_stability_test.cc for 10 s, examples/stability/ for 30 s).
  const SlopeRun run = shake_seed_slope(0.0, 4.0, RayleighDamping{0.0, 0.0});
  // Bishop FS 1.57: no mechanism. Local yielding at the toe corner, where the elastic stress
  // concentrates, is allowed: at most the few particles within one kernel support (4.8 m) of it.
  const Vec2 toe = landmarks(Scenario{}.geometry).toe;
  EXPECT_LE(run.summary.failed_particles, 4);
  if (run.first_failure.found()) {
    EXPECT_LT((run.first_failure.where() - toe).norm(), 4.8);
  }
  EXPECT_LT(run.summary.max_displacement, 0.01);  // m: elastic creep only, no sliding
  EXPECT_FALSE(run.summary.slip_surface_formed);
  // At rest: the soil rings with the out-of-balance left by gravity loading, of the order of the
  // kinetic energy at its end, and nothing grows (the criterion, 10 x; measured 1.26 x
  // here, 0.0148 against 0.0118 J/m, and the same over 30 s in examples/stability/seed-soil-2m).
  std::printf(
      "[regression] gravity alone, no Rayleigh: max K %.3g J/m, %.2f x K at the end of "
      "loading\n",
      run.first_failure.max_kinetic(),
      run.first_failure.max_kinetic() / run.summary.gravity.kinetic_energy);
  EXPECT_LE(run.first_failure.max_kinetic(), 10.0 * run.summary.gravity.kinetic_energy);
}

TEST(SeedSlope, DisplacementGrowsWithAmplitudeAndFailureStartsAtTheToe) {
  const Vec2 toe = landmarks(Scenario{}.geometry).toe;  // (30, 10) m
  double previous = 0.0;
  for (double amplitude : {400.0, 500.0, 600.0}) {
    const SlopeRun run = shake_seed_slope(amplitude, 10.0);
    EXPECT_GT(run.summary.crest_displacement, previous) << amplitude << " gal";
    previous = run.summary.crest_displacement;
    ASSERT_TRUE(run.first_failure.found()) << amplitude << " gal exceeds k_y: soil must fail";
    // Within two kernel supports (9.6 m) of the toe, the stress concentration of the face.
    EXPECT_LT((run.first_failure.where() - toe).norm(), 9.6) << amplitude << " gal";
    EXPECT_TRUE(run.summary.slip_surface_formed) << amplitude << " gal";
  }
}

}  // namespace
}  // namespace slopesph::testing
