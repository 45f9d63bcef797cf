// Free-field sides on a compliant base together (issue 17 items 3 and 4; solver/free_field.h,
// solver/compliant_base.h): the ground beside the model is then a layer on the same elastic
// half-space, so a level elastic layer responds as the laterally infinite layer on that
// half-space whatever the width of the model:
//  - a narrow and a wide domain give the same surface record (within the 2 %), and the
//    periodic layer's on the same base;
//  - at f1 = Vs / 4H each amplifies the outcrop motion by the closed form's 1 / alpha (Kramer
//    1996 ch. 7, alpha = rho_s Vs / (rho_r Vr), as absorbing_base_test.cc);
//  - the energy budget closes with the side dashpots', the free field's and the base dashpots'
//    work in it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "solver/damping.h"
#include "solver/simulation_impl.h"
#include "tests/verification/column.h"
#include "tests/verification/report.h"

namespace slopesph::testing {
namespace {

constexpr double kVs = 100.0, kHalfSpaceVs = 200.0;  // m/s: alpha = 0.5 (equal densities)
constexpr double kDensity = 2000.0, kNu = 0.25;      // kg/m^3, as absorbing_base_test
constexpr double kHeight = 10.0, kSpacing = 0.5;     // m: f1 = 2.5 Hz, 20 particles over H
constexpr double kAmplitude = 0.1;                   // m/s^2: elastic, linear

double modulus_for(double vs) { return 2.0 * kDensity * vs * vs * (1.0 + kNu); }

// Keeps each sample's surface record and the left free-field column's surface displacement.
class Recorder : public Observer {
 public:
  explicit Recorder(const SimulationImpl& sim) : sim_(sim) {}
  void on_sample(const Sample& sample) override {
    time.push_back(sample.time);
    acceleration.push_back(sample.monitors.at(0).acceleration.x());
    displacement.push_back(sample.monitors.at(0).displacement.x());
    const FreeFieldColumn& c = sim_.free_field().side(0).column;
    column.push_back(c.empty() ? 0.0 : c.displacement_at(c.top()));
  }
  std::vector<double> time, acceleration, displacement, column;  // s, m/s^2, m, m

 private:
  const SimulationImpl& sim_;
};

struct LayerRecord {
  std::vector<double> time;
  std::vector<double> surface;       // m/s^2, absolute horizontal acceleration at the top
  std::vector<double> displacement;  // m, the top's relative to the outcrop motion
  std::vector<double> column;        // m, the free-field column's top (0 without free field)
  Summary summary;
  Energies end;  // the account's terms at the end
};

// A level layer `width` wide on the compliant base of a half-space twice as fast, no gravity.
Scenario level_layer(double width, SideBoundary sides) {
  Scenario s = elastic_column({width, kHeight, kSpacing});
  s.discretization.side_boundary = sides;
  Material& soil = s.materials[0];
  soil.density = kDensity;
  soil.poisson_ratio = kNu;
  soil.youngs_modulus = modulus_for(kVs);
  s.base.type = BaseBoundary::Type::compliant;
  s.base.youngs_modulus = modulus_for(kHalfSpaceVs);
  s.ground_motion.motion_at = GroundMotion::RecordedAt::outcrop;
  // The centre column's top: in the narrow model it sees both walls' ghosts.
  s.output.monitors = {{"surface", Vec2(0.5 * width, kHeight)}};
  s.output.sample_interval = 0.002;
  s.output.frame_interval = 1e3;
  return s;
}

LayerRecord run(const Scenario& s) {
  SimulationImpl sim(s, {1});
  Recorder recorder(sim);
  LayerRecord r;
  r.summary = sim.run(recorder, CancelToken{});
  r.end = sim.energies();
  r.time = std::move(recorder.time);
  r.surface = std::move(recorder.acceleration);
  r.displacement = std::move(recorder.displacement);
  r.column = std::move(recorder.column);
  return r;
}

// Shaken by a ramped sine of f1 (two cycles in, six to settle, six read, two out), undamped.
LayerRecord shake(double width, SideBoundary sides) {
  Scenario s = level_layer(width, sides);
  const double f1 = kVs / (4.0 * kHeight);
  GroundMotion& g = s.ground_motion;
  g.type = GroundMotion::Type::sine;
  g.frequency = f1;
  g.amplitude = kAmplitude;
  g.ramp = 2.0 / f1;
  g.duration = 2.0 * g.ramp + 12.0 / f1;
  return run(s);
}

// One cycle of 2 Hz, 0.2 m/s^2 outcrop acceleration and 2 s after it, Rayleigh damping 5 % at f1
// and 5 f1 (free_field_test's pulse and damping).
LayerRecord pulse(double width, SideBoundary sides) {
  Scenario s = level_layer(width, sides);
  const double f1 = kVs / (4.0 * kHeight);
  s.damping = rayleigh_from_ratio(0.05, f1, 5.0 * f1);
  GroundMotion& g = s.ground_motion;
  g.type = GroundMotion::Type::record;
  g.time_step = 0.001;
  g.acceleration.assign(2501, 0.0);
  for (std::size_t k = 0; k <= 500; ++k)
    g.acceleration[k] = 0.2 * std::sin(2.0 * kPi * 2.0 * static_cast<double>(k) * g.time_step);
  return run(s);
}

// Steady-state amplitude over the outcrop's: least squares on sin and cos of f1 over the six
// cycles after the settling ones (absorbing_base_test's fit).
double amplification(const LayerRecord& r) {
  const double f1 = kVs / (4.0 * kHeight), w = 2.0 * kPi * f1;
  const double start = 8.0 / f1, end = 14.0 / f1;
  double ss = 0, sc = 0, cc = 0, ys = 0, yc = 0;
  for (std::size_t k = 0; k < r.time.size(); ++k) {
    if (r.time[k] < start || r.time[k] > end) continue;
    const double sn = std::sin(w * r.time[k]), cs = std::cos(w * r.time[k]);
    ss += sn * sn, sc += sn * cs, cc += cs * cs, ys += r.surface[k] * sn, yc += r.surface[k] * cs;
  }
  const double det = ss * cc - sc * sc;
  return std::hypot((ys * cc - yc * sc) / det, (yc * ss - ys * sc) / det) / kAmplitude;
}

TEST(FreeFieldOnCompliantBase, LevelLayerAmplifiesAsOnTheHalfSpaceInANarrowAndAWideDomain) {
  const LayerRecord narrow = shake(4.0 * kSpacing, SideBoundary::free_field);
  const LayerRecord wide = shake(80.0 * kSpacing, SideBoundary::free_field);
  // The laterally infinite layer on the same compliant base (absorbing_base_test's reference).
  const LayerRecord periodic = shake(4.0 * kSpacing, SideBoundary::periodic);
  const double alpha = kVs / kHalfSpaceVs;
  for (const auto& [name, r] : {std::pair{"narrow (2 m)", &narrow}, std::pair{"wide (40 m)", &wide},
                                std::pair{"periodic", &periodic}}) {
    // The closed form at f1 within the 5 % (the periodic layer at 0.5 m: 0.5 %).
    expect_relative(std::string("free-field sides on a compliant base, ") + name + ", |A(f1)|",
                    amplification(*r), 1.0 / alpha, 0.05);
    const EnergyBudget& b = r->summary.energy;
    std::printf(
        "[validation] %s: balance error %.3g %%, base dashpots %.4g J/m, side dashpots "
        "%.4g J/m, free-field stress %.4g J/m\n",
        name, 100.0 * b.balance_error, b.base_dashpot_work, r->end.side_dashpot_work,
        r->end.side_stress_work);
    // Elastic and undamped: a correct explicit account closes to a few 0.1 % (the 0.5 % of
    // energy_budget_test and absorbing_base_test).
    EXPECT_LT(b.balance_error, 0.005) << name;
  }
  // The 2 % between the widths, on the amplification. Not asserted: the undamped
  // records at resonance (the most sensitive of all: what differs decays only by radiation).
  expect_relative("amplification, narrow against wide", amplification(narrow), amplification(wide),
                  0.02);
  std::printf(
      "[validation] undamped surface record, narrow against wide %.3f %%, narrow "
      "against periodic %.3f %% (of the reference's peak)\n",
      100.0 * record_difference(narrow.surface, wide.surface),
      100.0 * record_difference(narrow.surface, periodic.surface));
}

TEST(FreeFieldOnCompliantBase, LevelLayerRespondsAsTheColumnInANarrowAndAWideDomain) {
  const LayerRecord narrow = pulse(4.0 * kSpacing, SideBoundary::free_field);
  const LayerRecord wide = pulse(80.0 * kSpacing, SideBoundary::free_field);
  const LayerRecord periodic = pulse(4.0 * kSpacing, SideBoundary::periodic);
  const auto compare = [](const char* name, const std::vector<double>& a,
                          const std::vector<double>& b) {
    const double d = record_difference(a, b);
    std::printf("[validation] pulse on a compliant base, %s: max difference %.3f %%\n", name,
                100.0 * d);
    return d;
  };
  EXPECT_LE(compare("narrow against wide", narrow.displacement, wide.displacement), 0.02);
  EXPECT_LE(compare("narrow against its column", narrow.displacement, narrow.column), 0.02);
  EXPECT_LE(compare("wide against its column", wide.displacement, wide.column), 0.02);
  // Not asserted: the periodic lattice layer is not the free field's shear beam (as on the
  // rigid base, docs/validation.md).
  compare("narrow against periodic", narrow.displacement, periodic.displacement);
  // The check can fail: roller sides hold the narrow model's side columns and the base columns
  // under them.
  const LayerRecord rollers = pulse(4.0 * kSpacing, SideBoundary::roller);
  EXPECT_GT(
      compare("rollers narrow against free-field wide", rollers.displacement, wide.displacement),
      0.5);
  for (const auto& [name, r] : {std::pair{"narrow", &narrow}, std::pair{"wide", &wide}}) {
    const EnergyBudget& b = r->summary.energy;
    std::printf(
        "[validation] pulse, %s: balance error %.3g %%, base dashpots %.4g J/m, side "
        "dashpots %.4g J/m, free-field stress %.4g J/m, Rayleigh %.4g J/m\n",
        name, 100.0 * b.balance_error, b.base_dashpot_work, r->end.side_dashpot_work,
        r->end.side_stress_work, r->end.rayleigh);
    EXPECT_LT(b.balance_error, 0.02);  // an elastic run with Rayleigh damping (energy_budget_test)
  }
}

}  // namespace
}  // namespace slopesph::testing
