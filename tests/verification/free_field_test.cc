// Free-field side boundaries (issue 17 item 3; solver/free_field.h): the ground beside the model
// responds as a level site, so a level layer responds as the 1D column whatever the width of the
// model (energy-and-boundaries.md section 4), and on the seed slope the side columns no longer
// slide down their walls (issue 12 item 6).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "solver/damping.h"
#include "solver/simulation_impl.h"
#include "solver/trust.h"
#include "tests/verification/column.h"
#include "tests/verification/report.h"

namespace slopesph::testing {
namespace {

constexpr double kHeight = 20.0;   // m: the layer of site_response_test, f1 = 3.588 Hz
constexpr double kSpacing = 1.0;   // m
constexpr double kDuration = 2.5;  // s: the pulse and about eight periods of mode 1 after it

RayleighDamping layer_damping() {
  const double f1 = shear_wave_speed(Material{}) / (4.0 * kHeight);
  return rayleigh_from_ratio(0.05, f1, 5.0 * f1);  // 5 % at f1 and 5 f1, as site_response_test
}

// A one-cycle sine pulse of 2 Hz, 0.2 m/s^2 (elastic: the soil never yields).
double pulse(double t) { return t < 0.5 ? 0.2 * std::sin(2.0 * kPi * 2.0 * t) : 0.0; }

// Surface displacement relative to the base: the centre column's top particle in the SPH model,
// and the left free-field column's top (empty without free-field sides).
struct LayerResponse {
  double dt = 0.0;  // s between the samples, the first at dt
  std::vector<double> surface, column;
  double balance_error = 0.0;
  double balance_error_without_sides = 0.0;  // the same account with the sides' work left out
  Energies end;
};

LayerResponse shake_layer(double width, SideBoundary sides) {
  Scenario s = elastic_column({width, kHeight, kSpacing});
  s.discretization.side_boundary = sides;
  s.damping = layer_damping();
  SimulationImpl sim(s, {1});
  const std::vector<std::size_t> centre = lattice_column(sim.particles(), 0.5 * width);
  const std::size_t top = centre.back();
  sim.start_free_field();  // the run's switch from rollers when shaking begins
  sim.measure_highest_frequency(300);
  const double dt = sim.stable_step(true);
  auto forcing = [](double t) { return Forcing{Vec2(-pulse(t), 0.0), 0.0, true, true}; };
  sim.evaluate(dt, forcing(0.0));
  auto without_sides = [](Energies e) {
    e.side_dashpot_work = e.side_stress_work = 0.0;
    return e;
  };
  BalanceTracker balance(sim.energies()), blind(without_sides(sim.energies()));
  LayerResponse out;
  out.dt = dt;
  for (double t = 0.0; t < kDuration;) {
    sim.step(dt, forcing(t + dt));
    t += dt;
    out.surface.push_back(sim.particles().displacement[top].x());
    const FreeFieldColumn& column = sim.free_field().side(0).column;
    out.column.push_back(column.empty() ? 0.0 : column.displacement_at(column.top()));
    balance.add(sim.energies());
    blind.add(without_sides(sim.energies()));
  }
  out.balance_error = balance.error();
  out.balance_error_without_sides = blind.error();
  out.end = sim.energies();
  return out;
}

// The closed-form response of the damped shear beam of height H on a rigid base (Kramer 1996
// ch. 7) by modal superposition: u(H, t) = sum_n Gamma_n phi_n(H) q_n(t), phi_n = sin(k_n y),
// k_n = (2n - 1) pi / 2H, Gamma_n phi_n(H) = (-1)^(n+1) 4 / ((2n - 1) pi), and
// q_n'' + 2 xi_n w_n q_n' + w_n^2 q_n = -a_g(t), w_n = k_n Vs, xi_n the Rayleigh ratio at w_n
// (section 4). 30 modes (the 30th at 104 Hz, far above the 2 Hz pulse); each integrated by RK4
// at a twentieth of the record's step (error far below 0.01 %), sampled at the record's times.
std::vector<double> shear_beam_surface(double height, double dt, std::size_t samples) {
  const double vs = shear_wave_speed(Material{});
  const RayleighDamping damping = layer_damping();
  std::vector<double> surface(samples, 0.0);
  for (int n = 1; n <= 30; ++n) {
    const double k = (2.0 * n - 1.0) * kPi / (2.0 * height), w = k * vs;
    const double xi = rayleigh_ratio(damping, w);
    const double participation = (n % 2 == 1 ? 4.0 : -4.0) / ((2.0 * n - 1.0) * kPi);
    auto rate = [&](double t, double q, double qd) {
      return std::pair{qd, -pulse(t) - 2.0 * xi * w * qd - w * w * q};
    };
    double q = 0.0, qd = 0.0, t = 0.0;
    const int substeps = 20;
    const double h = dt / substeps;
    for (std::size_t s = 0; s < samples; ++s) {
      for (int m = 0; m < substeps; ++m) {
        const auto [a1, b1] = rate(t, q, qd);
        const auto [a2, b2] = rate(t + 0.5 * h, q + 0.5 * h * a1, qd + 0.5 * h * b1);
        const auto [a3, b3] = rate(t + 0.5 * h, q + 0.5 * h * a2, qd + 0.5 * h * b2);
        const auto [a4, b4] = rate(t + h, q + h * a3, qd + h * b3);
        q += h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
        qd += h / 6.0 * (b1 + 2.0 * b2 + 2.0 * b3 + b4);
        t += h;
      }
      surface[s] += participation * q;
    }
  }
  return surface;
}

void expect_same_record(const char* name, const std::vector<double>& ours,
                        const std::vector<double>& reference, double tolerance) {
  const double difference = record_difference(ours, reference);
  std::printf(
      "[validation] %s: max difference %.3f %% of the reference's peak, tolerance %.1f %%\n", name,
      100.0 * difference, 100.0 * tolerance);
  EXPECT_LE(difference, tolerance) << name;
}

double peak(const std::vector<double>& v) {
  double p = 0.0;
  for (double x : v) p = std::max(p, std::abs(x));
  return p;
}

TEST(FreeFieldSides, LevelLayerRespondsAsTheColumnInANarrowAndAWideDomain) {
  // The 1D reference: the laterally infinite layer of the periodic model (same lattice).
  const LayerResponse periodic = shake_layer(4.0, SideBoundary::periodic);
  const LayerResponse narrow = shake_layer(4.0, SideBoundary::free_field);
  const LayerResponse wide = shake_layer(40.0, SideBoundary::free_field);
  const LayerResponse rollers = shake_layer(4.0, SideBoundary::roller);
  // The SPH base pins the motion at its first row, half a spacing below the soil: the lattice
  // layer is a shear beam dp / 2 taller (docs/validation.md), and so is the free-field column.
  const std::vector<double> beam =
      shear_beam_surface(kHeight + 0.5 * kSpacing, narrow.dt, narrow.surface.size());
  std::printf(
      "[validation] level layer, peak surface displacement: shear beam %.5g m, free-field "
      "4 m %.5g m, 40 m %.5g m, the free-field column %.5g m, periodic %.5g m, rollers "
      "4 m %.5g m\n",
      peak(beam), peak(narrow.surface), peak(wide.surface), peak(narrow.column),
      peak(periodic.surface), peak(rollers.surface));
  // The 2 %: the same surface record whatever the width, and the 1D column's. Measured
  // 1.0 % between the widths (the narrow model's particles all see both walls' ghosts).
  expect_same_record("free-field narrow (4 m) against wide (40 m)", narrow.surface, wide.surface,
                     0.02);
  expect_same_record("free-field narrow (4 m) against the free-field column", narrow.surface,
                     narrow.column, 0.02);
  expect_same_record("free-field wide (40 m) against the free-field column", wide.surface,
                     wide.column, 0.02);
  expect_same_record("free-field narrow (4 m) against the shear beam", narrow.surface, beam, 0.02);
  // The column itself against the closed form: central differences at dz ~ dp, 21 nodes over
  // the height, disperse mode 1 by (k dz)^2 / 24 ~ 2e-4: 0.5 % leaves room for the phase of the
  // higher modes the pulse excites.
  expect_same_record("the free-field column against the shear beam", narrow.column, beam, 0.005);
  // Not asserted, see docs/validation.md: the periodic lattice layer's own record.
  std::printf("[validation] periodic layer against the shear beam: max difference %.3f %%\n",
              100.0 * record_difference(periodic.surface, beam));
  // The check can fail: rollers hold the narrow model's side columns, and with them most of it.
  EXPECT_GT(record_difference(rollers.surface, beam), 0.5);
  // The budget closes with the sides' work in it (the layer's budget is elastic with Rayleigh:
  // the 2 % target of the energy-budget checks).
  for (const auto& [name, r] : {std::pair{"4 m", narrow}, std::pair{"40 m", wide}})
    std::printf(
        "[validation] free-field layer %s: balance error %.3g %% (%.3g %% with the sides' "
        "work left out), dashpots %.4g J/m, free-field stress %.4g J/m, base %.4g J/m\n",
        name, 100.0 * r.balance_error, 100.0 * r.balance_error_without_sides,
        r.end.side_dashpot_work, r.end.side_stress_work, r.end.base_work);
  for (const LayerResponse* r : {&narrow, &wide}) {
    EXPECT_LE(r->balance_error, 0.02);  // the target of an elastic run with Rayleigh damping
    // The check with teeth, as energy_budget_test's: a correct account closes to a few 0.1 %
    // (measured 0.13 and 0.15 %), one that misses a term by more than 0.5 %; the same samples
    // with the sides' two terms left out miss by 1.6 and 5.9 %.
    EXPECT_LT(r->balance_error, 0.005);
    EXPECT_GT(r->balance_error_without_sides, 0.005);
  }
}

TEST(FreeFieldSides, ARunResumedFromASnapshotTakesTheSameSteps) {
  // The columns' state is part of the snapshot (solver/snapshot.h): 300 steps, a snapshot, 300
  // more, against a second simulation restored from it and taken 300 steps: bitwise the same.
  Scenario s = elastic_column({4.0, kHeight, kSpacing});
  s.discretization.side_boundary = SideBoundary::free_field;
  s.damping = layer_damping();
  auto forcing = [](double t) { return Forcing{Vec2(-pulse(t), 0.0), 0.0, true, true}; };
  SimulationImpl first(s, {1});
  first.start_free_field();
  const double dt = first.stable_step(true);
  first.evaluate(dt, forcing(0.0));
  double t = 0.0;
  for (int k = 0; k < 300; ++k, t += dt) first.step(dt, forcing(t + dt));
  const RunSnapshot snapshot = first.snapshot();
  SimulationImpl second(s, {1});
  second.restore(snapshot);
  for (int k = 0; k < 300; ++k, t += dt) {
    first.step(dt, forcing(t + dt));
    second.step(dt, forcing(t + dt));
  }
  const Particles &a = first.particles(), &b = second.particles();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a.position[i], b.position[i]) << i;
    EXPECT_EQ(a.velocity[i], b.velocity[i]) << i;
  }
  EXPECT_EQ(first.free_field().state(), second.free_field().state());
  EXPECT_EQ(first.energies().side_stress_work, second.energies().side_stress_work);
  EXPECT_NE(first.energies().side_dashpot_work, 0.0) << "the pulse reached the dashpots";
}

// The seed slope (the examples' 60 m toe platform) at 2 m, 600 gal: at the end of the shaking,
// the largest difference of vertical displacement between a wall column's particle and its
// neighbour one column inward at the same starting height, for each wall (issue 12 item 6's
// measure, docs/validation.md "Walls and the mechanism"); the same between the second and third
// columns, the soil's own shear there; and the largest settlement of the right wall column.
struct WallSlide {
  double left = 0.0, right = 0.0, left_inner = 0.0, right_inner = 0.0;  // m
  double right_settlement = 0.0;                                        // m
  Summary summary;
};

bool warns(const std::vector<Warning>& warnings, const std::string& code) {
  return std::any_of(warnings.begin(), warnings.end(),
                     [&](const Warning& w) { return w.code == code; });
}

WallSlide shake_seed_slope(SideBoundary sides) {
  Scenario s;
  s.geometry.slope.toe_width = 60.0;
  s.discretization.particle_spacing = 2.0;
  s.discretization.side_boundary = sides;
  s.ground_motion.duration = 6.0;  // s of the 20 of the examples, as energy_budget_test
  s.ground_motion.ramp = 1.5;
  s.damping = rayleigh_from_ratio(0.05, 1.0, 10.0);
  s.output.frame_interval = 100.0;  // frames are not looked at
  SimulationImpl sim(s, {1});       // one thread: the results do not depend on it
  const std::vector<Vec2> start(
      sim.particles().position.begin(),
      sim.particles().position.begin() + static_cast<long>(sim.particles().soil));
  Observer quiet;
  WallSlide out;
  out.summary = sim.run(quiet, CancelToken{});
  const ModelDomain domain = model_domain(s);
  const double dp = s.discretization.particle_spacing;
  const Particles& p = sim.particles();
  // The particle that starts at (x, y), or none.
  auto at = [&](double x, double y) -> long {
    for (std::size_t i = 0; i < start.size(); ++i)
      if (std::abs(start[i].x() - x) < 1e-6 && std::abs(start[i].y() - y) < 1e-6)
        return static_cast<long>(i);
    return -1;
  };
  auto slide = [&](double x_outer, double step) {
    double largest = 0.0;
    for (std::size_t i = 0; i < start.size(); ++i) {
      if (std::abs(start[i].x() - x_outer) > 1e-6) continue;
      const long j = at(x_outer + step, start[i].y());
      if (j < 0) continue;
      largest = std::max(largest, std::abs(p.displacement[i].y() -
                                           p.displacement[static_cast<std::size_t>(j)].y()));
    }
    return largest;
  };
  const double left = domain.walls.left + 0.5 * dp, right = domain.walls.right - 0.5 * dp;
  out.left = slide(left, dp);
  out.right = slide(right, -dp);
  out.left_inner = slide(left + dp, dp);
  out.right_inner = slide(right - dp, -dp);
  for (std::size_t i = 0; i < start.size(); ++i)
    if (std::abs(start[i].x() - right) < 1e-6)
      out.right_settlement = std::max(out.right_settlement, -p.displacement[i].y());
  return out;
}

TEST(FreeFieldSides, SeedSlopeWallColumnsNoLongerSlideDownTheirWalls) {
  const WallSlide rollers = shake_seed_slope(SideBoundary::roller);
  const WallSlide free_field = shake_seed_slope(SideBoundary::free_field);
  for (const auto& [name, r] : {std::pair{"rollers", rollers}, std::pair{"free field", free_field}})
    std::printf(
        "[validation] seed slope 2 m, 6 s of 600 gal, %s: wall column against its "
        "neighbour %.3f m (left), %.3f m (right); next two columns %.3f m, %.3f m; right "
        "wall column settles %.3f m; crest %.3f m; balance error %.3g %%\n",
        name, r.left, r.right, r.left_inner, r.right_inner, r.right_settlement,
        r.summary.crest_displacement, 100.0 * r.summary.energy.balance_error);
  // The wall column moves with the ground beside the slope: it slips against its neighbour by no
  // more than the soil one column inward shears (measured 0.50 against 0.54 m at the right wall,
  // where the soil under the crest yields in the free field too, docs/validation.md), and by
  // less than on rollers (0.62 m); at the toe side, where nothing yields, by about a millimetre.
  // Same input, same output: the margins are measured, not noise.
  EXPECT_LE(free_field.right, free_field.right_inner);
  EXPECT_LT(free_field.right, rollers.right);
  EXPECT_LT(free_field.left, 0.01);
  // What rollers let the wall column do and the free field does not: slide down the wall. The
  // right wall column settles 3.10 m on rollers in these 6 s, 0.89 m with free-field sides (with
  // the crest block it belongs to: the crest settles about as much).
  EXPECT_LT(free_field.right_settlement, 0.5 * rollers.right_settlement);
  EXPECT_LE(free_field.summary.energy.balance_error, 0.03);  // the seed failure case's target
  // Why the right wall column still shears: the level ground beside the crest fails. The right
  // free-field column (50 m of the seed soil) reaches its strength under 600 gal, the left one
  // (20 m under the toe platform, which carries it) does not; the summary says so, and the run
  // warns free_field_failed, not of a wall. Beside rollers the same column, watched only, fails
  // the same way: it is built from the same end of loading and driven by the same base motion,
  // only its steps differ (its own sub-steps against the coupled model's), so its failed span
  // agrees to within a cell (dz = 1.96 m here).
  const HeightRange& right = free_field.summary.free_field_failure[1];
  const HeightRange& watched = rollers.summary.free_field_failure[1];
  std::printf(
      "[validation] the right free-field column failed from y = %.3g to %.3g m (free-field "
      "sides), from y = %.3g to %.3g m (watched beside rollers)\n",
      right.bottom, right.top, watched.bottom, watched.top);
  EXPECT_FALSE(right.empty());
  EXPECT_TRUE(free_field.summary.free_field_failure[0].empty());
  EXPECT_TRUE(warns(free_field.summary.warnings, "free_field_failed"));
  ASSERT_FALSE(watched.empty());
  EXPECT_NEAR(watched.bottom, right.bottom, 2.0);
  EXPECT_NEAR(watched.top, right.top, 2.0);
  EXPECT_TRUE(rollers.summary.free_field_failure[0].empty());
  EXPECT_TRUE(warns(rollers.summary.warnings, "free_field_failed"));
}

}  // namespace
}  // namespace slopesph::testing
