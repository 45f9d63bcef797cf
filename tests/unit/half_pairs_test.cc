// The deterministic half-pair driver (solver/half_pairs.h): each pair visited once adds to both
// ends; the sums equal a plain loop over the full list, and are bitwise the same for any thread
// count and any split of the work between threads.
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "solver/half_pairs.h"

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
  HalfPairSums<PairSum> sums;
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

}  // namespace
}  // namespace slopesph
