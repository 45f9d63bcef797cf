// Spencer's method (stability/spencer.h) against what it must give: with phi = 0 the moment
// balance alone fixes F, so it is Bishop's and the closed form c L R / sum W x; a published case
// (Fredlund & Krahn 1977, case 1); the equilibrium of every slice at the converged (F, theta),
// checked force by force; the default slope beside Bishop; and a clear "no solution".
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "stability/bishop.h"
#include "stability/limit_equilibrium.h"
#include "stability/spencer.h"

namespace slopesph::stability {
namespace {

Strength strength_of(const Scenario& scenario) {
  const Material& soil = scenario.materials[0];
  return {soil.cohesion_peak, std::tan(soil.friction_angle_peak),
          soil.density * scenario.gravity_loading.gravity};
}

SlipMass only_mass(const Scenario& scenario, const SlipCircle& circle, int slices) {
  const std::vector<SlipMass> masses =
      slip_masses(soil_section(scenario.geometry), circle, slices, 0.0);
  EXPECT_EQ(masses.size(), 1u);
  return masses.empty() ? SlipMass{} : masses.front();
}

// The slices' geometry, written here from the Slice fields (not slice_terms.h): the slope faces
// -x in every case below, so alpha = atan(base_slope) drives the mass.
double alpha_of(const Slice& s) { return std::atan(s.base_slope); }
double base_length(const Slice& s) {
  return s.width * std::sqrt(1.0 + s.base_slope * s.base_slope);
}

// phi = 0: F = c L R / sum W (x - xc + kh d), L the length of the slip surface (the chords),
// d the centre's height above each slice's centre of mass.
double closed_form_phi0(const SlipMass& mass, const SlipCircle& circle, double c, double gamma,
                        double kh) {
  double length = 0.0, moment = 0.0;
  for (const Slice& s : mass.slices) {
    length += base_length(s);
    moment +=
        gamma * s.area * ((s.x - circle.centre.x()) + kh * (circle.centre.y() - s.centroid_y));
  }
  return c * length * circle.radius / moment;
}

Scenario purely_cohesive_slope() {
  Scenario scenario;  // the default 45-degree slope, 40 m high, with phi = 0
  scenario.materials[0].friction_angle_peak = 0.0;
  return scenario;
}

TEST(Spencer, WithoutFrictionMomentsAloneFixTheFactorOfSafety) {
  const Scenario scenario = purely_cohesive_slope();
  const Strength strength = strength_of(scenario);
  // Toe circles, a deeper one, two out in the face; with and without kh.
  const SlipCircle circles[] = {{Vec2(30.0, 85.0), 76.0},
                                {Vec2(60.0, 75.0), 40.0},
                                {Vec2(37.4, 77.5), 68.3},
                                {Vec2(55.0, 70.0), 45.0},
                                {Vec2(50.0, 60.0), 45.0}};
  int solved = 0;
  for (const SlipCircle& circle : circles) {
    const SlipMass mass = only_mass(scenario, circle, 40);
    for (const double kh : {0.0, 0.2}) {
      const SpencerSolution spencer = spencer_factor_of_safety(mass, circle, strength, kh);
      if (!spencer.converged) {
        // Moments fix F, but no theta may balance the forces at it (NoSolution... below): then
        // the answer is absent, with its reason, not Bishop's F passed off as Spencer's.
        EXPECT_NE(spencer.failure.find("no interslice force angle"), std::string::npos)
            << spencer.failure;
        continue;
      }
      ++solved;
      const double closed =
          closed_form_phi0(mass, circle, strength.cohesion, strength.unit_weight, kh);
      // 1e-9: Newton's residuals end below 1e-12 of the weight, F to about 1e-11; Bishop's
      // fixed point is exact in one step with phi = 0.
      EXPECT_NEAR(spencer.factor_of_safety, closed, 1e-9 * closed) << circle.radius << " " << kh;
      EXPECT_NEAR(bishop_factor_of_safety(mass, circle, strength, kh), closed, 1e-9 * closed);
    }
  }
  EXPECT_GE(solved, 7);  // measured 7 of the 10; the check must not pass by solving none
}

TEST(Spencer, WithoutFrictionTheYieldCoefficientIsTheClosedForm) {
  const Scenario scenario = purely_cohesive_slope();
  const Strength strength = strength_of(scenario);
  const SlipCircle circle{Vec2(30.0, 85.0), 76.0};
  const SlipMass mass = only_mass(scenario, circle, 40);
  // F = 1: kh = (c L R - sum W (x - xc)) / sum W d.
  double length = 0.0, gravity = 0.0, seismic = 0.0;
  for (const Slice& s : mass.slices) {
    length += base_length(s);
    gravity += strength.unit_weight * s.area * (s.x - circle.centre.x());
    seismic += strength.unit_weight * s.area * (circle.centre.y() - s.centroid_y);
  }
  const double closed = (strength.cohesion * length * circle.radius - gravity) / seismic;
  const SpencerSolution spencer = spencer_yield_coefficient(mass, circle, strength);
  ASSERT_TRUE(spencer.converged) << spencer.failure;
  EXPECT_NEAR(spencer.seismic_coefficient, closed, 1e-9);  // the iteration's tolerance
  EXPECT_NEAR(bishop_yield_coefficient(mass, circle, strength), closed, 1e-9);
}

// Fredlund & Krahn (1977, "Comparison of slope stability methods of analysis", Can. Geotech. J.
// 14(3), 429-439), case 1: a 2H:1V slope 40 ft high, 60 ft of crest and 30 ft of toe platform,
// 20 ft of foundation, c' = 600 psf, phi' = 20, gamma = 120 pcf, dry, the circle of centre
// (120, 90) ft and radius 80 ft of their right-facing section: (50, 90) here, mirrored. F is
// dimensionless in c / (gamma H), so the numbers are used as they are.
TEST(Spencer, FredlundAndKrahnCaseOne) {
  Scenario scenario;
  scenario.geometry.slope = {40.0, std::atan(0.5), 60.0, 30.0, 20.0};
  const Strength strength{600.0, std::tan(degrees_to_radians(20.0)), 120.0};
  const SlipCircle circle{Vec2(50.0, 90.0), 80.0};
  const SlipMass mass = only_mass(scenario, circle, 40);
  const SpencerSolution spencer = spencer_factor_of_safety(mass, circle, strength, 0.0);
  ASSERT_TRUE(spencer.converged) << spencer.failure;
  // Published: Spencer 2.073, lambda = tan(theta) 0.237; Bishop 2.080. Measured: 2.0720 and
  // 0.260 (MacSlope's verification of the same case: 2.076, 0.261), Bishop 2.0760.
  // 0.5 %: their slices are fewer and of unstated widths (40 against 640 here differ 0.01 %).
  EXPECT_NEAR(spencer.factor_of_safety, 2.073, 0.005 * 2.073);
  EXPECT_NEAR(bishop_factor_of_safety(mass, circle, strength, 0.0), 2.080, 0.005 * 2.080);
  // 0.03 in tan(theta): the angle is ill-determined on circles (F changes by 0.2 % between
  // theta = 0 and the solution), and the two published values differ by 0.024.
  EXPECT_NEAR(std::tan(spencer.interslice_angle), 0.237, 0.03);
}

// The slices' own equilibrium at Spencer's (F, theta, kh), solved here as vectors: each slice
// takes E from its toe-side neighbour (at theta above the horizontal, towards the crest), and its
// base normal N and the crest-side force E' follow from its two force equations with
// S = (c l + N tan(phi)) / F. The last E' is what the ends leave unbalanced; the moment about
// the centre is of W, kh W (at the centre of mass), S (tangential, lever R) and N (through it).
struct Residual {
  double end_force;  // of the weight
  double moment;     // of sum W R
};

Residual slice_equilibrium(const SlipMass& mass, const SlipCircle& circle, const Strength& st,
                           double f, double theta, double kh) {
  const Vec2 along_e(std::cos(theta), std::sin(theta));
  double e = 0.0, weight = 0.0, moment = 0.0;
  for (const Slice& s : mass.slices) {  // toe (low x) to crest
    const double a = alpha_of(s), w = st.unit_weight * s.area;
    const Vec2 normal(-std::sin(a), std::cos(a)), tangent(std::cos(a), std::sin(a));  // up-slope
    // N n + S t - E' e_dir = -(W + kh W + E e_dir), S = (c l + N tan(phi)) / F: two equations
    // in N and E'.
    const Vec2 known =
        Vec2(-kh * w, -w) + e * along_e + (st.cohesion * base_length(s) / f) * tangent;
    const Vec2 n_column = normal + (st.tan_phi / f) * tangent;
    const double det = n_column.x() * (-along_e.y()) - (-along_e.x()) * n_column.y();
    const double n = (-known.x() * (-along_e.y()) - (-along_e.x()) * (-known.y())) / det;
    const double e_next = (n_column.x() * (-known.y()) - (-known.x()) * n_column.y()) / det;
    const double shear = (st.cohesion * base_length(s) + n * st.tan_phi) / f;
    moment += w * (s.x - circle.centre.x()) + kh * w * (circle.centre.y() - s.centroid_y) -
              shear * circle.radius;
    weight += w;
    e = e_next;
  }
  return {e / weight, moment / (weight * circle.radius)};
}

TEST(Spencer, EverySliceIsInEquilibriumAtTheSolution) {
  Scenario fk;
  fk.geometry.slope = {40.0, std::atan(0.5), 60.0, 30.0, 20.0};
  const Strength fk_strength{600.0, std::tan(degrees_to_radians(20.0)), 120.0};
  const Scenario seed;
  const struct {
    const Scenario* scenario;
    Strength strength;
    SlipCircle circle;
    double kh;
  } cases[] = {{&fk, fk_strength, {Vec2(50.0, 90.0), 80.0}, 0.0},
               {&fk, fk_strength, {Vec2(50.0, 90.0), 80.0}, 0.15},
               {&seed, strength_of(seed), {Vec2(30.0, 85.0), 76.0}, 0.0},
               {&seed, strength_of(seed), {Vec2(30.0, 85.0), 76.0}, 0.2}};
  for (const auto& c : cases) {
    const SlipMass mass = only_mass(*c.scenario, c.circle, 40);
    const SpencerSolution s = spencer_factor_of_safety(mass, c.circle, c.strength, c.kh);
    ASSERT_TRUE(s.converged) << s.failure;
    const Residual r =
        slice_equilibrium(mass, c.circle, c.strength, s.factor_of_safety, s.interslice_angle, c.kh);
    // 1e-9 of the weight: the solver's residuals end below 1e-12, and these sums of 40 slices
    // are of order 1; a wrong theta of 0.1 degree leaves about 1e-3 (next check).
    EXPECT_NEAR(r.end_force, 0.0, 1e-9) << c.kh;
    EXPECT_NEAR(r.moment, 0.0, 1e-9) << c.kh;
    const Residual off = slice_equilibrium(mass, c.circle, c.strength, s.factor_of_safety,
                                           s.interslice_angle + degrees_to_radians(0.1), c.kh);
    EXPECT_GT(std::abs(off.end_force) + std::abs(off.moment), 1e-6);  // the check can fail
  }
}

TEST(Spencer, NoSolutionIsSaidAndNotANumber) {
  // The default slope's Bishop critical circle, seed soil (c 143 kPa, phi 5.9): the force
  // equilibrium's F stays above the moment one's for every theta (measured: at least 1.608
  // against 1.567), so parallel side forces cannot hold it.
  const Scenario seed;
  const SlipCircle circle{Vec2(42.35, 64.77), 56.15};
  const SpencerSolution s =
      spencer_factor_of_safety(only_mass(seed, circle, 40), circle, strength_of(seed), 0.0);
  EXPECT_FALSE(s.converged);
  EXPECT_NE(s.failure.find("no interslice force angle"), std::string::npos) << s.failure;
}

TEST(Spencer, DefaultSlopeBesideBishop) {
  const LimitEquilibriumResult r = analyse(Scenario{}, LimitEquilibriumOptions{});
  ASSERT_TRUE(r.found);
  const SpencerAnswers& s = r.spencer;
  ASSERT_TRUE(s.computed);
  EXPECT_FALSE(s.on_bishop_circle.converged);  // the previous test's circle
  // ... absent, and said so: his least F is then over other circles (below), not a second
  // opinion on Bishop's mechanism.
  const std::vector<Warning> said = spencer_warnings(s, r.critical.factor_of_safety);
  ASSERT_EQ(said.size(), 1u);
  EXPECT_EQ(said[0].code, "spencer_off_bishop_circle");
  EXPECT_NE(said[0].message.find("no interslice force angle"), std::string::npos)
      << said[0].message;
  EXPECT_NE(said[0].message.find("+3.1 %"), std::string::npos) << said[0].message;
  ASSERT_TRUE(s.critical.solution.converged) << s.critical.solution.failure;
  ASSERT_TRUE(s.yield.solution.converged) << s.yield.solution.failure;
  // The classic observation (Fredlund & Krahn 1977; Duncan & Wright 2014, ch. 6): on a circle,
  // Bishop's simplified method and Spencer's agree within a few percent. On Spencer's critical
  // circle, 2 % (measured 0.01 %):
  const SlipCircle& circle = s.critical.critical.circle;
  const double bishop_there = bishop_factor_of_safety(only_mass(Scenario{}, circle, 40), circle,
                                                      strength_of(Scenario{}), 0.0);
  EXPECT_NEAR(s.critical.solution.factor_of_safety, bishop_there, 0.02 * bishop_there);
  // Over circles, Spencer's least F lies where his solutions begin (the circles nearer Bishop's
  // have none): 1.6136 against Bishop's 1.5655, +3.1 %. Asserted: not below Bishop's minimum,
  // within 4 % above it.
  EXPECT_GT(s.critical.solution.factor_of_safety, r.critical.factor_of_safety);
  EXPECT_LT(s.critical.solution.factor_of_safety, 1.04 * r.critical.factor_of_safety);
  // k_y: 2 % of Bishop's 0.3344 (measured 0.3296, -1.4 %).
  EXPECT_NEAR(s.yield.solution.seismic_coefficient, r.yield_coefficient,
              0.02 * r.yield_coefficient);
  // Spencer's yield circle has F = 1 there by his own method.
  const SlipCircle& yc = s.yield.critical.circle;
  const SpencerSolution at_ky =
      spencer_factor_of_safety(only_mass(Scenario{}, yc, 40), yc, strength_of(Scenario{}),
                               s.yield.solution.seismic_coefficient);
  ASSERT_TRUE(at_ky.converged) << at_ky.failure;
  EXPECT_NEAR(at_ky.factor_of_safety, 1.0, 1e-9);
  EXPECT_NEAR(at_ky.interslice_angle, s.yield.solution.interslice_angle, 1e-6);
}

}  // namespace
}  // namespace slopesph::stability
