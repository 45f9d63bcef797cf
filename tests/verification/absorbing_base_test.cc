// Issue 17 item 4: the compliant base (solver/compliant_base.h), Lysmer & Kuhlemeyer (1969)
// dashpots with the outcrop motion entering as an upward incident wave, against closed forms:
//  - a vertically propagating S pulse in a level elastic layer leaves through the base with
//    under 5 % of its energy reflected (an impedance-matched dashpot absorbs a normally incident
//    wave exactly; the rigid base, the control, keeps all of it);
//  - a uniform elastic layer on a stiffer elastic half-space amplifies the outcrop motion at
//    f1 = Vs / 4H by 1 / alpha, alpha = rho_s Vs / (rho_r Vr) the impedance ratio (Kramer 1996,
//    ch. 7: |A| = 1 / sqrt(cos^2 kH + alpha^2 sin^2 kH), energy-and-boundaries.md section 4);
//  - the energy budget closes with the dashpots' work in it.
// Equal densities of soil and half-space throughout (density contrasts between particles are
// refused for now, materials.h); the impedance ratio comes from the moduli.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "solver/elasticity.h"
#include "solver/simulation_impl.h"
#include "solver/trust.h"
#include "tests/verification/column.h"
#include "tests/verification/report.h"

namespace slopesph::testing {
namespace {

constexpr double kVs = 100.0;        // m/s, the layer's shear-wave speed
constexpr double kDensity = 2000.0;  // kg/m^3, soil and half-space
constexpr double kNu = 0.25;         // Vp = sqrt(3) Vs: a modest P speed keeps the step long

// G = rho Vs^2, E = 2 G (1 + nu) for a shear-wave speed `vs`.
double modulus_for(double vs) { return 2.0 * kDensity * vs * vs * (1.0 + kNu); }

// A periodic level layer of height H (a laterally infinite layer: vertically propagating waves)
// on a compliant base whose half-space has shear-wave speed `half_space_vs`, or on the rigid base.
Scenario level_layer(double height, double spacing, bool compliant, double half_space_vs) {
  Scenario s = elastic_column({4.0 * spacing, height, spacing});
  s.discretization.side_boundary = SideBoundary::periodic;
  Material& soil = s.materials[0];
  soil.density = kDensity;
  soil.poisson_ratio = kNu;
  soil.youngs_modulus = modulus_for(kVs);
  if (compliant) {
    s.base.type = BaseBoundary::Type::compliant;
    s.base.youngs_modulus = modulus_for(half_space_vs);
  }
  s.output.monitors = {{"surface", Vec2(2.0 * spacing, height)}};
  s.output.sample_interval = 0.002;
  s.output.frame_interval = 1e3;  // frames are not looked at
  return s;
}

class Recorder : public Observer {
 public:
  void on_sample(const Sample& sample) override { samples.push_back(sample); }
  std::vector<Sample> samples;
};

struct LayerRun {
  Summary summary;
  std::vector<Sample> samples;
};

LayerRun run(const Scenario& s) {
  SimulationImpl sim(s, {1});
  Recorder recorder;
  LayerRun r;
  r.summary = sim.run(recorder, CancelToken{});
  r.samples = std::move(recorder.samples);
  return r;
}

// The layer's wave energy K + U (no gravity: U is the wave's alone) at the sample nearest `time`.
double wave_energy_at(const std::vector<Sample>& samples, double time) {
  const auto nearest = std::min_element(samples.begin(), samples.end(), [&](auto& a, auto& b) {
    return std::abs(a.time - time) < std::abs(b.time - time);
  });
  return nearest->energies.kinetic + nearest->energies.strain;
}

// An S pulse: one cycle of outcrop acceleration A sin(2 pi t / T0), so the incident velocity
// (A T0 / 4 pi)(1 - cos 2 pi t / T0) is a smooth bump that returns to rest, 10 m long at Vs.
// H = 20 m: the pulse is wholly in the layer from T0 = 0.1 s until its front, reflected at the
// surface, is back at the base at 2H / Vs = 0.4 s; its tail has left by T0 + 2H / Vs = 0.5 s.
// What is left after that is what the base reflected (undamped elastic layer: it stays).
constexpr double kPulseHeight = 20.0, kPulse = 0.1, kPulseRun = 0.7;  // m, s, s

double reflected_energy_fraction(bool compliant, double spacing) {
  Scenario s = level_layer(kPulseHeight, spacing, compliant, kVs);
  GroundMotion& g = s.ground_motion;
  g.type = GroundMotion::Type::record;
  g.time_step = 0.001;
  g.acceleration.assign(static_cast<std::size_t>(kPulseRun / g.time_step) + 1, 0.0);
  for (std::size_t k = 0; static_cast<double>(k) * g.time_step <= kPulse; ++k)
    g.acceleration[k] = 0.5 * std::sin(2.0 * kPi * static_cast<double>(k) * g.time_step / kPulse);
  const LayerRun r = run(s);
  const double inside = wave_energy_at(r.samples, 0.25);  // the whole pulse in the layer
  double left = 0.0;  // the largest of what remains once the pulse has gone
  for (const Sample& sample : r.samples)
    if (sample.time >= 0.55) left = std::max(left, wave_energy_at(r.samples, sample.time));
  std::printf("[validation] S pulse, %s base, %.2g m: energy in the layer %.4g J/m, after it "
              "left %.4g J/m (%.3g %%), balance error %.3g %%, dashpot work %.4g J/m\n",
              compliant ? "compliant" : "rigid", spacing, inside, left, 100.0 * left / inside,
              100.0 * r.summary.energy.balance_error, r.summary.energy.base_dashpot_work);
  // The energy account closes with the dashpots' work in it (undamped elastic, as
  // energy_budget_test's 0.5 %: a correct explicit scheme leaves a few 0.1 %).
  EXPECT_LT(r.summary.energy.balance_error, 0.005);
  return left / inside;
}

TEST(AbsorbingBase, SPulseLeavesThroughTheCompliantBase) {
  // The target: under 5 % of the pulse's energy reflected (|R| < 0.22). Measured 3.25 %.
  const double reflected = reflected_energy_fraction(true, 0.5);
  EXPECT_LT(reflected, 0.05);
  // What it reflects is the discretisation's: the soil meets the dashpot through the base rows'
  // kernel overlap, a thin compliant layer about a spacing thick (|R| ~ k d / 2 for a layer of
  // thickness d, 0.16 at the pulse's 10 m wavelength and d = 0.5 m), so |R| ~ dp and the
  // reflected energy ~ dp^2: halving the spacing must at least halve it (measured 0.79 %, a
  // factor 4.1).
  EXPECT_LT(reflected_energy_fraction(true, 0.25), 0.5 * reflected);
  // The control: the rigid base reflects everything, so the measure can see a reflection (the
  // layer is undamped and inviscid: only the time integration's round-off moves it).
  EXPECT_GT(reflected_energy_fraction(false, 0.5), 0.95);
}

// Steady-state |surface absolute acceleration| / |outcrop acceleration| at f (Hz): a ramped sine,
// the amplitude fitted (least squares on sin and cos) over whole cycles after the transient.
double amplification(double half_space_vs, double f_hz, double spacing) {
  const double height = 10.0, amplitude = 0.1;  // m, m/s^2 (small: elastic, linear)
  Scenario s = level_layer(height, spacing, true, half_space_vs);
  GroundMotion& g = s.ground_motion;
  g.type = GroundMotion::Type::sine;
  g.frequency = f_hz;
  g.amplitude = amplitude;
  g.ramp = 2.0 / f_hz;  // two cycles in, two out
  const double settle = 6.0 / f_hz, window = 6.0 / f_hz;  // after the ramp; 6 cycles read
  g.duration = 2.0 * g.ramp + settle + window;
  const LayerRun r = run(s);
  const double w = 2.0 * kPi * f_hz, start = g.ramp + settle;
  double ss = 0, sc = 0, cc = 0, ys = 0, yc = 0;
  for (const Sample& sample : r.samples) {
    if (sample.time < start || sample.time > start + window) continue;
    const double sn = std::sin(w * sample.time), cs = std::cos(w * sample.time);
    const double y = sample.monitors.at(0).acceleration.x();
    ss += sn * sn, sc += sn * cs, cc += cs * cs, ys += y * sn, yc += y * cs;
  }
  const double det = ss * cc - sc * sc;
  const double a = (ys * cc - yc * sc) / det, b = (yc * ss - ys * sc) / det;
  std::printf("[validation] layer on a half-space of Vr = %.0f m/s at %.3g Hz, %.2g m: balance "
              "error %.3g %%\n",
              half_space_vs, f_hz, spacing, 100.0 * r.summary.energy.balance_error);
  EXPECT_LT(r.summary.energy.balance_error, 0.005);  // as the pulse's
  return std::hypot(a, b) / amplitude;
}

TEST(AbsorbingBase, LayerOnHalfSpaceAmplifiesByOneOverImpedanceRatio) {
  const double f1 = kVs / (4.0 * 10.0);  // 2.5 Hz
  for (const double vr : {200.0, 400.0}) {
    const double alpha = kVs / vr;  // equal densities
    // Kramer (1996) ch. 7 at kH = pi / 2: 1 / alpha, within the 5 %. At 0.25 m (40
    // particles over H). The lattice layer's own resonance lies below Vs / 4H by an amount
    // proportional to the spacing (the layer reaches into the base rows' kernel overlap): a sweep
    // puts the peak at 2.33 Hz (0.5 m) and 2.43 Hz (0.25 m), where |A| is 1 / alpha to 0.2 % for
    // both ratios; at 0.5 m the sharper alpha = 0.25 peak then gives 3.74 (6.5 % low) at 2.5 Hz.
    expect_relative("layer on half-space, alpha = " + std::to_string(alpha) + ", |A(f1)|",
                    amplification(vr, f1, 0.25), 1.0 / alpha, 0.05);
  }
}

// A dashpot base has no stiffness: static reactions whose total missed the weight would sink the
// model at a steady speed (8.5 mm in 6.4 s on this layer, before hold_reactions set the total to
// the weight). A 10 m layer, gravity loading of 2 s, then 3 s at rest on the compliant base.
TEST(AbsorbingBase, AtRestUnderGravityTheCompliantBaseStaysPut) {
  Scenario s = level_layer(10.0, 0.5, true, kVs);
  s.gravity_loading = GravityLoading{2.0, 0.05, kStandardGravity};
  s.ground_motion.duration = 3.0;
  SimulationImpl sim(s, {1});
  Recorder recorder;
  sim.run(recorder, CancelToken{});
  const Particles& p = sim.particles();
  Vec2 mean = Vec2::Zero();
  for (std::size_t b = p.soil; b < p.real; ++b) mean += p.displacement[b];
  mean /= static_cast<double>(p.real - p.soil);
  std::printf("[validation] layer at rest on a compliant base, 3 s: base displacement (%.3g, %.3g) m\n",
              mean.x(), mean.y());
  // Measured 1e-8 m; the surface settles 1e-4 m as the end of gravity loading finds equilibrium,
  // and a total that missed the weight by 0.1 % would move the base by about 2e-3 m in 3 s.
  EXPECT_LT(mean.norm(), 1e-6);
}

// The seed slope at 4 m (coarse: a property of the account, not a response) on a compliant base (the half-space the soil's own: no impedance
// contrast), elastic and undamped, 300 gal at 1.2 Hz for 3 s with roller sides: the budget closes
// with the dashpots' work, which is what the rigid base's account lacks.
TEST(AbsorbingBase, SlopeBudgetClosesWithTheDashpotsWork) {
  Scenario s;
  s.discretization.particle_spacing = 4.0;
  s.base.type = BaseBoundary::Type::compliant;
  s.ground_motion.amplitude = 300.0 * kGal;
  s.ground_motion.duration = 3.0;
  s.ground_motion.ramp = 1.0;
  s.damping = {0.0, 0.0};
  s.output.frame_interval = 12.0;
  make_elastic_and_inviscid(s);
  SimulationImpl sim(s, {2});
  Recorder recorder;
  const Summary summary = sim.run(recorder, CancelToken{});
  const EnergyBudget& b = summary.energy;
  std::vector<Energies> without_dashpots;
  for (const Sample& sample : recorder.samples) {
    without_dashpots.push_back(sample.energies);
    without_dashpots.back().base_dashpot_work = 0.0;
  }
  BalanceTracker missing(without_dashpots.front());
  for (const Energies& e : without_dashpots) missing.add(e);
  const Energies end = sim.energies();
  std::printf("[validation] seed slope on a compliant base, 300 gal: work in %.4g J/m (base motion "
              "%.4g, dashpots %.4g, gravity %.4g, base particles' stress %.4g), stored %.4g J/m "
              "(kinetic at the end %.4g), balance error %.3g %%, without the dashpots' work "
              "%.3g %%\n",
              b.work_in, end.base_work, b.base_dashpot_work, end.gravity_work, end.boundary_work,
              b.stored, end.kinetic, 100.0 * b.balance_error, 100.0 * missing.error());
  // The dashpots only take energy out (a dashpot's power is -Z v^2; the static reactions'
  // share is small on an elastic slope that returns to its place).
  EXPECT_LT(b.base_dashpot_work, 0.0);
  // energy_budget_test's bound for an elastic undamped slope on the rigid base: a correct
  // explicit scheme closes to a few 0.1 %; a term left out misses by several %.
  EXPECT_LT(b.balance_error, 0.005);
  EXPECT_GT(missing.error(), 0.005) << "the dashpots' work is a real part of the account";
}

}  // namespace
}  // namespace slopesph::testing
