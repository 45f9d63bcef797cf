// Deliverable 3 of the solver issue: a closed energy budget (energy-and-boundaries.md section 2).
// Over the shaking, K + U - (K + U)(0) = W_gravity + W_base + W_boundary - D_Rayleigh -
// D_viscosity - D_plastic (observer.h Energies); summary.energy.balance_error is the largest miss
// over the samples relative to the largest energy that moved (trust.h BalanceTracker). Targets:
// elastic undamped shaken slope <= 1 %, elastic with Rayleigh <= 2 %, the seed failure case
// <= 3 %. Leapfrog with the velocities of every term at one time level leaves a residual that
// shrinks with dt (energy-and-boundaries.md section 2): a few 0.1 % on an elastic undamped run;
// several % means a missing term or an operator that does work of its own (non-conservative).
//
// The seed slope at 2 m, 1.2 Hz sine with 1.5 s ramps, 6 s of shaking instead of the 20 s of the
// examples (measured at 20 s, commit 3be0458: 0.16 % undamped, 0.086 % with Rayleigh, 6.7e-5 for
// the 600 gal failure case).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "solver/damping.h"
#include "solver/simulation_impl.h"
#include "solver/trust.h"
#include "tests/verification/column.h"

namespace slopesph::testing {
namespace {

constexpr double kShaking = 6.0;  // s

// The energies of every sample, and the smallest value each cumulative dissipation took over
// them: a dissipation is never negative at any time, not only at the end.
class BudgetRecorder : public Observer {
 public:
  void on_sample(const Sample& sample) override {
    const Energies& e = sample.energies;
    min_rayleigh = std::min(min_rayleigh, e.rayleigh);
    min_viscosity = std::min(min_viscosity, e.viscosity);
    min_plastic = std::min(min_plastic, e.plastic);
    samples.push_back(e);
  }
  double min_rayleigh = 0.0, min_viscosity = 0.0, min_plastic = 0.0;  // J/m
  std::vector<Energies> samples;
};

// The balance error of the recorded samples with the base's work left out, as an account that
// missed it, or an operator whose boundary does work that goes nowhere (the extrapolated base
// stress before boundaries.h's advance_base_stress), would see it.
double balance_error_without_base_work(const std::vector<Energies>& samples) {
  auto without_base = [](Energies e) {
    e.boundary_work = 0.0;
    return e;
  };
  BalanceTracker tracker(without_base(samples.front()));
  for (const Energies& e : samples) tracker.add(without_base(e));
  return tracker.error();
}

struct BudgetRun {
  Summary summary;
  Energies end;  // the stocks and integrals at the end of the shaking
  BudgetRecorder recorder;
};

enum class Soil { elastic, seed };

Scenario shaken(double amplitude_gal, Soil soil, bool rayleigh) {
  Scenario s;
  s.discretization.particle_spacing = 2.0;
  s.ground_motion.type = GroundMotion::Type::sine;
  s.ground_motion.amplitude = amplitude_gal * kGal;
  s.ground_motion.duration = kShaking;
  s.ground_motion.ramp = 1.5;
  s.damping = rayleigh ? rayleigh_from_ratio(0.05, 1.0, 10.0) : RayleighDamping{0.0, 0.0};
  s.output.frame_interval = 2.0 * kShaking;  // frames are not looked at
  if (soil == Soil::elastic) make_elastic_and_inviscid(s);
  return s;
}

BudgetRun run_budget(const std::string& name, const Scenario& s) {
  SimulationImpl sim(s, {2});
  BudgetRun r;
  r.summary = sim.run(r.recorder, CancelToken{});
  r.end = sim.energies();
  const EnergyBudget& b = r.summary.energy;
  std::printf(
      "[validation] energy budget, %s: work in %.4g J/m (gravity %.4g, base %.4g, boundary "
      "%.4g), stored %.4g J/m, dissipated %.4g J/m (Rayleigh %.4g, viscosity %.4g, plastic "
      "%.4g), balance error %.3g %%, %ld steps\n",
      name.c_str(), b.work_in, r.end.gravity_work, r.end.base_work, r.end.boundary_work, b.stored,
      b.dissipated, r.end.rayleigh, r.end.viscosity, r.end.plastic, 100.0 * b.balance_error,
      r.summary.steps);
  EXPECT_GT(r.recorder.samples.size(), 500u) << "every 0.01 s sample of the shaking is recorded";
  EXPECT_GT(std::abs(b.work_in), 0.0) << "the shaking must move energy for the ratio to mean much";
  // Signs: every dissipation is >= 0 at every sample.
  EXPECT_GE(r.recorder.min_rayleigh, 0.0);
  EXPECT_GE(r.recorder.min_viscosity, 0.0);
  EXPECT_GE(r.recorder.min_plastic, 0.0);
  EXPECT_GE(b.dissipated, 0.0);
  EXPECT_EQ(r.end.artificial_stress_work, 0.0) << "the artificial stress is off by default";
  return r;
}

bool has_warning(const Summary& s, const std::string& code) {
  return std::any_of(s.warnings.begin(), s.warnings.end(),
                     [&](const Warning& w) { return w.code == code; });
}

TEST(EnergyBudget, ElasticUndampedSlopeClosesToOnePercent) {
  const BudgetRun r = run_budget("elastic, undamped, 300 gal", shaken(300.0, Soil::elastic, false));
  // Nothing dissipates: no Rayleigh damping, no viscosity, no yield. These are structural zeros
  // (each term is a sum of products with a zero coefficient or a zero plastic rate), not results
  // of arithmetic that could round, so they are compared exactly.
  EXPECT_EQ(r.end.rayleigh, 0.0);
  EXPECT_EQ(r.end.viscosity, 0.0);
  EXPECT_EQ(r.end.plastic, 0.0);
  EXPECT_EQ(r.summary.energy.dissipated, 0.0);
  EXPECT_LE(r.summary.energy.balance_error, 0.01);  // the target
  // The check with teeth: a correct explicit scheme closes to a few 0.1 % (measured 0.16 % over
  // 20 s, 0.17 % over these 6 s); an operator that does work of its own shows as a growing
  // residual of a few % (energy-and-boundaries.md section 2), as would a term left out of the
  // account. 0.5 % sits between the two.
  EXPECT_LT(r.summary.energy.balance_error, 0.005);
  EXPECT_FALSE(has_warning(r.summary, "energy_balance"));
  // ... and it would see one: the energy the soil and the base exchange (the base's work, -310
  // J/m of 2527 J/m in) is what a boundary that does not store it creates or loses. Left out,
  // the same samples miss by far more than 0.5 %.
  const double without_base = balance_error_without_base_work(r.recorder.samples);
  std::printf(
      "[validation] elastic undamped, balance error with the base's work left out: %.3g %%\n",
      100.0 * without_base);
  EXPECT_GT(without_base, 0.005);
}

TEST(EnergyBudget, ElasticSlopeWithRayleighClosesToTwoPercent) {
  const BudgetRun r = run_budget("elastic, Rayleigh 5 % at 1 and 10 Hz, 300 gal",
                                 shaken(300.0, Soil::elastic, true));
  EXPECT_GT(r.end.rayleigh, 0.0) << "Rayleigh damping dissipates";
  EXPECT_EQ(r.end.viscosity, 0.0);
  EXPECT_EQ(r.end.plastic, 0.0);
  EXPECT_LE(r.summary.energy.balance_error, 0.02);  // the target
  EXPECT_FALSE(has_warning(r.summary, "energy_balance"));
}

TEST(EnergyBudget, SeedFailureCaseClosesToThreePercent) {
  // examples/seed-600gal-2m.json shortened: seed soil, default viscosity, Rayleigh 5 %, 600 gal.
  const BudgetRun r = run_budget("seed soil, Rayleigh, 600 gal", shaken(600.0, Soil::seed, true));
  EXPECT_GT(r.end.rayleigh, 0.0);
  EXPECT_GT(r.end.viscosity, 0.0) << "the default artificial viscosity dissipates";
  EXPECT_GT(r.end.plastic, 0.0) << "600 gal exceeds k_y = 0.33: the slope yields";
  EXPECT_LE(r.summary.energy.balance_error, 0.03);  // the target
  EXPECT_FALSE(has_warning(r.summary, "energy_balance"));
}

// A water table (solver/pore_pressure.h): the forces take the total stress, the strain energy is
// the effective stress's, and the pore water's work on the skeleton closes the account.
TEST(EnergyBudget, SlopeWithAWaterTableClosesWithThePoreWatersWork) {
  Scenario s = shaken(600.0, Soil::seed, true);
  s.materials[0].saturated_density = 2000.0;
  // Below the toe platform (y = 10 m), rising under the face to 10 m below the crest (y = 50 m).
  s.water_table.vertices = {{0.0, 8.0}, {30.0, 8.0}, {70.0, 40.0}, {100.0, 40.0}};
  const BudgetRun r = run_budget("seed soil with a water table, Rayleigh, 600 gal", s);
  std::printf("[validation] water table: pore pressure work %.4g J/m\n", r.end.pore_pressure_work);
  EXPECT_NE(r.end.pore_pressure_work, 0.0);
  EXPECT_LE(r.summary.energy.balance_error, 0.03);  // the seed failure case's target
  EXPECT_FALSE(has_warning(r.summary, "energy_balance"));
  // Left out, the same samples miss by more (the check can fail).
  BalanceTracker dry(r.recorder.samples.front());
  for (Energies e : r.recorder.samples) {
    e.pore_pressure_work = 0.0;
    dry.add(e);
  }
  std::printf("[validation] water table, balance error with the pore water's work left out: "
              "%.3g %%\n", 100.0 * dry.error());
  EXPECT_GT(dry.error(), 2.0 * r.summary.energy.balance_error);
}

TEST(EnergyBudget, ARunWhoseBudgetMissesIsWarned) {
  Summary s;
  s.energy.work_in = 100.0;  // J/m
  s.energy.stored = 70.0;
  s.energy.dissipated = 10.0;
  s.energy.balance_error = 0.2;  // the account misses 20 J/m of 100
  const std::vector<Warning> warned = trust_warnings(s, Scenario{}, 760);
  ASSERT_EQ(warned.size(), 1u);
  EXPECT_EQ(warned[0].code, "energy_balance");
  EXPECT_NE(warned[0].message.find("20 %"), std::string::npos) << warned[0].message;

  s.energy.balance_error = 0.001;  // closes: nothing to say
  EXPECT_TRUE(trust_warnings(s, Scenario{}, 760).empty());
  s.energy.balance_error = std::numeric_limits<double>::quiet_NaN();  // an account that broke
  ASSERT_EQ(trust_warnings(s, Scenario{}, 760).size(), 1u);
}

}  // namespace
}  // namespace slopesph::testing
