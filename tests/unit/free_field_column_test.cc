// Where a free-field column (solver/free_field_column.h) says the level ground failed: the extent of
// its yielded cells, which the summary reports and free_field_failed warns of (solver/trust.h).
#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "solver/damping.h"
#include "solver/free_field_column.h"

namespace slopesph {
namespace {

constexpr double kDensity = 2000.0;       // kg/m^3
constexpr double kShearModulus = 2.0e7;   // Pa: Vs = 100 m/s
constexpr double kStrong = 2.0e5;         // Pa, the shear any cell but the weak ones carries
constexpr double kWeak = 2.0e4;           // Pa, the weak cells' (peak = residual: no drop)

std::vector<ColumnCell> cells(std::size_t n, const std::vector<std::size_t>& weak = {}) {
  std::vector<ColumnCell> out(n, ColumnCell{kDensity, kShearModulus, 0.0, kStrong, kStrong});
  for (std::size_t c : weak) out[c].peak_limit = out[c].residual_limit = kWeak;
  return out;
}

TEST(FreeFieldColumnFailure, TheRangeSpansTheYieldedCellsFromTheLowestBottomToTheHighestTop) {
  const std::size_t n = 10;
  FreeFieldColumn column(-0.25, 9.75, cells(n));  // dz = 1 m
  EXPECT_TRUE(column.yielded_range().empty());
  // The state's layout (u, v, a, internal per node; tau, yielded per cell): cells 3 and 7 yielded.
  std::vector<double> state = column.state();
  ASSERT_EQ(state.size(), 4 * (n + 1) + 2 * n);
  const std::size_t yielded = 4 * (n + 1) + n;
  state[yielded + 3] = state[yielded + 7] = 1.0;
  column.restore(state);
  const HeightRange range = column.yielded_range();
  ASSERT_FALSE(range.empty());
  EXPECT_DOUBLE_EQ(range.bottom, 2.75);  // cell 3's bottom
  EXPECT_DOUBLE_EQ(range.top, 7.75);     // cell 7's top
  state[yielded + 3] = 0.0;
  column.restore(state);
  EXPECT_DOUBLE_EQ(column.yielded_range().bottom, 6.75);  // one cell: its own extent
  EXPECT_DOUBLE_EQ(column.yielded_range().top, 7.75);
}

// A 10 m column of 20 cells, a weak layer in cells 8 and 9 (y = 4 to 5 m), under a horizontal body
// force b ramped slowly (5 s, about 12 periods of mode 1 at 2.5 Hz, 5 % damping) to 5 m/s^2, its
// final value held for 1 s. The column is statically determinate: cell c carries
// tau_c = rho b d_c, d_c the depth of its centre (the nodes above it hold rho d_c of mass), until
// a cell yields. The deepest weak cell, d = 5.75 m, reaches 20 kPa first (b = 1.74 m/s^2); the
// column above then slides on it, its acceleration taking up what the cell cannot carry, and
// cell 9 keeps 5.25 / 5.75 of 20 kPa (8.7 % below its strength); below the weak layer the
// strong cells carry at most 20 kPa + rho b 4 m = 60 kPa of their 200. One cell fails.
TEST(FreeFieldColumnFailure, AColumnPushedPastItsWeakLayerFailsInItsDeepestCellAlone) {
  const auto push = [](const std::vector<std::size_t>& weak, double largest_body) {
    FreeFieldColumn column(0.0, 10.0, cells(20, weak));
    const RayleighDamping damping = rayleigh_from_ratio(0.05, 2.5, 12.5);
    const double dt = 1e-3;  // s, a fifth of the CFL limit dz / Vs
    const auto body = [&](double t) { return largest_body * std::min(1.0, t / 5.0); };
    column.accelerate(body(0.0), damping, true, dt);
    for (double t = 0.0; t < 6.0; t += dt) {
      column.kick(dt);
      column.drift(dt);
      column.accelerate(body(t + dt), damping, true, dt);
    }
    return column.yielded_range();
  };
  const HeightRange failed = push({8, 9}, 5.0);
  ASSERT_FALSE(failed.empty());
  EXPECT_DOUBLE_EQ(failed.bottom, 4.0);  // cell 8, exactly: the flags are per cell
  EXPECT_DOUBLE_EQ(failed.top, 4.5);
  // Below the weak layer's strength everywhere (20 kPa at b = 1.74 m/s^2; 1.5 m/s^2 gives at most
  // 17.3 kPa, 14 % below it, quasi-statically): nothing yields.
  EXPECT_TRUE(push({8, 9}, 1.5).empty());
  // Without the weak layer the column carries 5 m/s^2: 97.5 kPa at the bottom, half its strength.
  EXPECT_TRUE(push({}, 5.0).empty());
}

// A cell whose static shear is already past its peak limit (a static profile across a material
// boundary) is clamped at its first step with no motion at all: not a failure under the motion,
// so the range leaves it out, and a column at rest reports none.
TEST(FreeFieldColumnFailure, ACellBuiltPastItsStrengthIsNotAFailureUnderTheMotion) {
  std::vector<ColumnCell> built = cells(20, {8});
  built[8].static_shear = 1.5 * kWeak;
  FreeFieldColumn column(0.0, 10.0, built);
  const RayleighDamping damping = rayleigh_from_ratio(0.05, 2.5, 12.5);
  const double dt = 1e-3;
  column.accelerate(0.0, damping, true, dt);
  for (int k = 0; k < 100; ++k) {
    column.kick(dt);
    column.drift(dt);
    column.accelerate(0.0, damping, true, dt);
  }
  EXPECT_TRUE(column.yielded_range().empty());
  // The cell was clamped all the same: its flag is in the state (the last n entries).
  const std::vector<double> state = column.state();
  EXPECT_EQ(state[state.size() - 20 + 8], 1.0);
}

}  // namespace
}  // namespace slopesph
