// The deterministic half-pair driver (solver/internal/half_pairs.h): each pair visited once adds to both
// ends; the sums equal a plain loop over the full list, and are bitwise the same for any thread
// count and any split of the work between threads.
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "solver/forces.h"
#include "solver/internal/half_pairs.h"
#include "solver/kernel.h"

namespace slopesph {
namespace {

// A row-ordered jittered lattice (as the solver's particles are), `receivers` of them first.
std::vector<Vec2> jittered_lattice(int columns, int rows, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  std::vector<Vec2> points;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < columns; ++c) points.emplace_back(c + jitter(random), r + jitter(random));
  return points;
}

// 40 x 30 points, rows 0-14 an exact unit lattice (regular groups) and rows 15-29 jittered.
std::vector<Vec2> half_regular_lattice() {
  std::vector<Vec2> x = jittered_lattice(40, 30, 5);
  for (std::size_t k = 0; k < 600; ++k) x[k] = Vec2(static_cast<double>(k % 40), k / 40);
  return x;
}

// An antisymmetric pair term (as the momentum terms are) and a symmetric one (as the CSPH
// moment is), both of the pair's separation only.
double odd_term(const Vec2& xi, const Vec2& xj) {
  const Vec2 d = xi - xj;
  return d.x() * std::exp(-d.y() * d.y());
}
double even_term(const Vec2& xi, const Vec2& xj) { return 1.0 / (1.0 + (xi - xj).squaredNorm()); }

std::vector<PairSum> half_pair_sums(const std::vector<Vec2>& x, const NeighbourList& list,
                                    std::size_t receivers, int threads,
                                    const std::vector<double>& forced_share = {}) {
  HalfPairSums sums;
  sums.resize(receivers);
  LoadBalance balance;
  balance.adapt(threads);
  if (!forced_share.empty()) balance.share = forced_share;
  const std::size_t block =
      list.span_receivers == receivers ? list.span : pair_index_span(list, receivers);
#pragma omp parallel num_threads(threads)
  for_each_half_pair(
      list, receivers, block, sums, balance,
      [&](std::size_t i, std::uint32_t, std::uint32_t j, PairSum& own, PairSum* partner) {
        const double odd = odd_term(x[i], x[j]), even = even_term(x[i], x[j]);
        own.v[0] += odd;
        own.v[1] += even;
        if (!partner) return;
        partner->v[0] -= odd;  // term(j, i) = -term(i, j)
        partner->v[1] += even;
      });
  std::vector<PairSum> totals(receivers);
  for (std::size_t i = 0; i < receivers; ++i) sums.total(i, totals[i]);
  return totals;
}

TEST(HalfPairs, SumsEqualThePlainFullListLoopAndDoNotDependOnThreadsOrSplit) {
  const std::vector<Vec2> x = jittered_lattice(40, 30, 7);
  const std::size_t receivers = 900;  // the last 300 points act as base: no sums of their own
  const double radius = 2.64;
  const NeighbourList half = find_neighbours(x, x.size(), radius, 1, receivers);
  const NeighbourList full = find_neighbours(x, x.size(), radius, 1);
  ASSERT_LT(half.pair_count(), full.pair_count());

  const std::vector<PairSum> one = half_pair_sums(x, half, receivers, 1);
  for (std::size_t i = 0; i < receivers; ++i) {
    double odd = 0.0, even = 0.0;
    for (std::uint32_t k = full.offsets[i]; k < full.offsets[i + 1]; ++k) {
      odd += odd_term(x[i], x[full.indices[k]]);
      even += even_term(x[i], x[full.indices[k]]);
    }
    // Round-off of ~20 terms of order 1 summed in another order.
    EXPECT_NEAR(one[i].v[0], odd, 1e-13) << "particle " << i;
    EXPECT_NEAR(one[i].v[1], even, 1e-13) << "particle " << i;
  }
  const std::vector<std::vector<PairSum>> others = {
      half_pair_sums(x, half, receivers, 2), half_pair_sums(x, half, receivers, 3),
      half_pair_sums(x, half, receivers, 2, {0.9, 0.1}),
      half_pair_sums(x, half, receivers, 2, {0.05, 0.95})};
  for (const std::vector<PairSum>& other : others) {
    for (std::size_t i = 0; i < receivers; ++i) {
      EXPECT_EQ(other[i].v[0], one[i].v[0]) << "particle " << i;  // bitwise
      EXPECT_EQ(other[i].v[1], one[i].v[1]) << "particle " << i;
    }
  }
}

TEST(HalfPairs, LoadBalanceMovesWorkTowardsTheFasterThread) {
  LoadBalance balance;
  balance.adapt(2);  // first call: equal shares, nothing measured
  EXPECT_EQ(balance.share, (std::vector<double>{0.5, 0.5}));
  balance.adapt(2);  // still nothing measured: unchanged
  EXPECT_EQ(balance.share, (std::vector<double>{0.5, 0.5}));
  balance.seconds = {2.0, 1.0};  // thread 0 took twice as long for the same share
  balance.adapt(2);
  // Balanced split: shares 1/3, 2/3; half-way from 1/2: 5/12 and 7/12.
  EXPECT_NEAR(balance.share[0], 5.0 / 12.0, 1e-15);
  EXPECT_NEAR(balance.share[1], 7.0 / 12.0, 1e-15);
  for (int call = 0; call < 50; ++call) {  // a thread that seems 1e6 times slower keeps a floor
    balance.seconds = {1.0, 1e-6};
    balance.adapt(2);
  }
  EXPECT_GT(balance.share[0], 0.04);  // 0.1 / threads, renormalised
  EXPECT_NEAR(balance.share[0] + balance.share[1], 1.0, 1e-15);
  balance.adapt(3);  // another team size starts over
  EXPECT_EQ(balance.share.size(), 3u);
  EXPECT_NEAR(balance.share[0], 1.0 / 3.0, 1e-15);
}

// The group schedule (NeighbourList::groups) on a lattice whose upper half is jittered: every
// scheduled group is what the loops assume. Regularity is a property of the list's indices, not
// of the positions (the group computes each pair from its own positions), so jittered rows whose
// neighbour sets are shifted copies group too.
TEST(HalfPairs, GroupScheduleHoldsOnlyRegularGroupsInsideBlocks) {
  const std::vector<Vec2> x = half_regular_lattice();
  const std::size_t receivers = 1200;
  const NeighbourList list = find_neighbours(x, x.size(), 2.64, 1, receivers);
  ASSERT_EQ(list.groups.size(), receivers);
  const std::size_t block = list.span;
  std::size_t grouped_regular = 0, grouped = 0;
  for (std::size_t i = 0; i < receivers; ++i) {
    const std::uint32_t count = list.groups[i];
    if (count == 0) continue;
    grouped += kGroup;
    if (i + kGroup <= 600) grouped_regular += kGroup;
    // Inside one block, not overlapping the next group.
    ASSERT_LE(i + kGroup, (i / block + 1) * block) << i;
    for (std::size_t l = 1; l < kGroup; ++l) ASSERT_EQ(list.groups[i + l], 0u) << i + l;
    const std::size_t block_end = std::min((i / block + 1) * block, receivers);
    for (std::size_t l = 0; l < kGroup; ++l) {
      ASSERT_EQ(list.offsets[i + l + 1] - list.upper[i + l], count) << i + l;
      for (std::uint32_t q = 0; q < count; ++q) {
        const std::uint32_t j = list.indices[list.upper[i + l] + q];
        ASSERT_EQ(j, list.indices[list.upper[i] + q] + l) << i + l;  // the shifted neighbourhood
        const std::uint32_t j0 = j - static_cast<std::uint32_t>(l);
        // The eight partners of an entry lie on one side of the block end and of the receivers.
        EXPECT_EQ(j0 < block_end, j0 + kGroup - 1 < block_end) << i;
        EXPECT_EQ(j0 < receivers, j0 + kGroup - 1 < receivers) << i;
      }
    }
  }
  // Rows 0-14 are a lattice: most of their receivers are grouped; row ends are not.
  EXPECT_GT(grouped_regular, 300u);
  EXPECT_LT(grouped, receivers);
}

// The pair-kernel pass (compute_pair_cache) on the same half-regular lattice: every receiver's
// entry holds dW/dr / r of the cubic spline at its separation, whether its receiver ran in a
// regular group (eight lanes from contiguous positions) or on its own; and a split between
// threads that starts inside a group changes no bit.
TEST(HalfPairs, PairKernelPassGivesTheSplineGradientInGroupsAndAlone) {
  Particles p;
  p.position = half_regular_lattice();
  p.soil = p.real = p.position.size();
  const CubicSplineKernel kernel(1.2);
  const NeighbourList list = find_neighbours(p.position, p.real, 2.64, 1, p.soil);
  PairCache one;
  compute_pair_cache(p, list, kernel, one, 1);
  std::size_t grouped = 0, checked = 0;
  for (std::size_t i = 0; i < p.soil; ++i) {
    grouped += list.groups[i] != 0 ? kGroup : 0;
    for (std::uint32_t k = list.upper[i]; k < list.offsets[i + 1]; ++k) {
      const double r = (p.position[i] - p.position[list.indices[k]]).norm();
      const double expected = r > 0.0 ? kernel.derivative(r) / r : 0.0;
      // The branch-free form and the kernel's own differ by a few roundings (1e-15 relative);
      // 1e-13 of the factor's scale W(0) / h^2 bounds them.
      const double scale = kernel.value(0.0) / (kernel.h() * kernel.h());
      EXPECT_NEAR(one.gradient_factor[k], expected, 1e-13 * scale) << i;
      ++checked;
    }
  }
  EXPECT_GT(grouped, 300u);  // both forms ran
  EXPECT_GT(checked, 5000u);

  // Thread 1 starts three receivers into a group, which stays with thread 0: every entry must
  // still be written (a fresh cache holds zeros), and with the value one thread gives.
  std::size_t inside = 0;
  for (std::size_t i = 400; i < p.soil && inside == 0; ++i)
    if (list.groups[i] != 0) inside = i + 3;
  ASSERT_GT(inside, 0u);
  PairCache two;
  const double first = (static_cast<double>(inside) + 0.5) / static_cast<double>(p.soil);
  two.kernel_balance.share = {first, 1.0 - first};
  two.kernel_balance.seconds = {0.0, 0.0};  // unmeasured: adapt() keeps the shares
  compute_pair_cache(p, list, kernel, two, 2);
  for (std::size_t i = 0; i < p.soil; ++i)
    for (std::uint32_t k = list.upper[i]; k < list.offsets[i + 1]; ++k)
      ASSERT_EQ(one.gradient_factor[k], two.gradient_factor[k]) << i;
}

}  // namespace
}  // namespace slopesph
