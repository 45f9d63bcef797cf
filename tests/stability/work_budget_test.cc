// The work of a limit-equilibrium analysis: the edge buckets that find a column's crossings
// (slip_circle.h) against visiting every edge, and the budget of slices cut
// (LimitEquilibriumOptions::max_slices), which bounds POST /analyses/limit-equilibrium.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "stability/limit_equilibrium.h"
#include "stability/slip_circle.h"

namespace slopesph::stability {
namespace {

// soil_column by visiting every edge, as it was before the buckets.
std::vector<Interval> every_edge_column(const Polygon& p, double x) {
  std::vector<double> crossings;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2& a = p[i];
    const Vec2& b = p[(i + 1) % p.size()];
    if ((a.x() <= x) == (b.x() <= x)) continue;
    crossings.push_back(a.y() + (x - a.x()) * (b.y() - a.y()) / (b.x() - a.x()));
  }
  std::sort(crossings.begin(), crossings.end());
  std::vector<Interval> column;
  for (std::size_t k = 0; k + 1 < crossings.size(); k += 2)
    column.push_back({crossings[k], crossings[k + 1]});
  return column;
}

// A 100 m wide comb: a base 10 m high with `teeth` teeth up to 50 m, edges of every slope,
// vertical and level ones included.
Polygon comb(int teeth) {
  Polygon p{{0.0, 0.0}, {100.0, 0.0}};
  const double w = 100.0 / teeth;
  for (int t = teeth - 1; t >= 0; --t) {
    const double x0 = t * w, top = 50.0 - 40.0 * t / teeth;
    p.push_back({x0 + w, 10.0});
    p.push_back({x0 + 0.75 * w, top});
    p.push_back({x0 + 0.5 * w, top});
    p.push_back({x0 + 0.25 * w, 10.0});
    p.push_back({x0 + 0.25 * w, 20.0 + t % 3});  // a vertical edge at a bucket's edge or not
  }
  p.push_back({0.0, 10.0});
  p.erase(p.begin() + 2);  // (100, 10) would repeat the first tooth's foot
  return p;
}

TEST(EdgeBuckets, FindTheColumnsThatVisitingEveryEdgeFinds) {
  Geometry geometry;
  geometry.type = Geometry::Type::polygon;
  geometry.vertices = comb(37);
  const SoilSection section = soil_section(geometry);
  std::vector<double> xs;
  for (const Vec2& v : section.outline) xs.push_back(v.x());  // the half-open ends exactly
  for (int i = -50; i <= 1050; ++i) xs.push_back(0.1 * i + 1e-3 * (i % 7));
  for (const double x : xs) {
    const std::vector<Interval> fast = soil_column(section, x);
    const std::vector<Interval> every = every_edge_column(section.outline, x);
    ASSERT_EQ(fast.size(), every.size()) << x;
    // Exactly equal: the same edges give the same crossings by the same arithmetic.
    for (std::size_t k = 0; k < fast.size(); ++k) {
      EXPECT_EQ(fast[k].bottom, every[k].bottom) << x;
      EXPECT_EQ(fast[k].top, every[k].top) << x;
    }
  }
  EXPECT_TRUE(soil_column(section, std::nan("")).empty());
}

LimitEquilibriumOptions quick_options() {
  LimitEquilibriumOptions options;
  options.seismic_coefficients = {0.2};
  options.spencer = false;
  return options;
}

TEST(WorkBudget, AnAnalysisWithinItIsTheSameAndOnePastItIsRefused) {
  const Scenario slope;  // the default slope
  const LimitEquilibriumResult free = analyse(slope, quick_options());
  ASSERT_TRUE(free.found);
  ASSERT_GT(free.slices_cut, free.trial_circles);  // a circle's mass has many slices

  LimitEquilibriumOptions exact = quick_options();
  exact.max_slices = free.slices_cut;
  const LimitEquilibriumResult within = analyse(slope, exact);
  EXPECT_EQ(within.slices_cut, free.slices_cut);
  EXPECT_EQ(within.critical.factor_of_safety, free.critical.factor_of_safety);
  EXPECT_EQ(within.yield_coefficient, free.yield_coefficient);

  // One slice short: the last one is cut describing the k_y circle, after every search.
  for (const long budget : {free.slices_cut - 1, free.slices_cut / 2}) {
    LimitEquilibriumOptions limited = quick_options();
    limited.max_slices = budget;
    try {
      analyse(slope, limited);
      ADD_FAILURE() << "no WorkBudgetExceeded at " << budget;
    } catch (const WorkBudgetExceeded& over) {
      EXPECT_EQ(over.max_slices, budget);
      EXPECT_EQ(over.searches, 3);  // static, k_h 0.2, k_y
      if (budget == free.slices_cut / 2) {
        EXPECT_LT(over.searches_done, over.searches);
      }
    }
  }
}

TEST(WorkBudget, EachSearchReportsItsProgress) {
  LimitEquilibriumOptions options = quick_options();
  options.spencer = true;
  std::vector<std::pair<int, int>> reports;
  options.on_search_done = [&reports](int done, int total) { reports.emplace_back(done, total); };
  analyse(Scenario{}, options);
  const std::vector<std::pair<int, int>> expected = {{1, 5}, {2, 5}, {3, 5}, {4, 5}, {5, 5}};
  EXPECT_EQ(reports, expected);
}

}  // namespace
}  // namespace slopesph::stability
