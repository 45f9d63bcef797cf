// The cell-linked list against the O(N^2) search (the pattern of SWIFT's test27cells): the same
// neighbours, in the same ascending order, for random and lattice clouds, after the particles
// move, with fewer queries than points (ghosts), and for any thread count.
#include <algorithm>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "solver/neighbour_search.h"

namespace slopesph {
namespace {

std::vector<Vec2> random_cloud(std::size_t n, const Vec2& low, const Vec2& high, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> ux(low.x(), high.x()), uy(low.y(), high.y());
  std::vector<Vec2> points(n);
  for (Vec2& p : points) p = {ux(random), uy(random)};
  return points;
}

std::vector<Vec2> lattice_cloud(int columns, int rows, double spacing, const Vec2& origin) {
  std::vector<Vec2> points;
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < columns; ++i)
      points.emplace_back(origin.x() + i * spacing, origin.y() + j * spacing);
  return points;
}

// Exact equality: both searches apply the same predicate |x_j - x_i|^2 < r^2 to the same
// doubles, so any difference is a missed or extra pair, not round-off.
void expect_same_as_brute_force(const std::vector<Vec2>& points, std::size_t queries,
                                double radius) {
  const NeighbourList reference = find_neighbours_brute_force(points, queries, radius);
  for (int threads : {1, 2}) {
    const NeighbourList fast = find_neighbours(points, queries, radius, threads);
    ASSERT_EQ(fast.query_count(), queries);
    EXPECT_EQ(fast.offsets, reference.offsets) << threads << " threads";
    EXPECT_EQ(fast.indices, reference.indices) << threads << " threads";
  }
}

TEST(NeighbourSearch, RandomCloudMatchesBruteForce) {
  const auto points = random_cloud(3000, {-7.0, 2.0}, {25.0, 13.0}, 11);
  expect_same_as_brute_force(points, points.size(), 1.2);
  const NeighbourList list = find_neighbours(points, points.size(), 1.2, 1);
  EXPECT_GT(list.pair_count(), 10 * points.size());  // the test is not vacuous
}

TEST(NeighbourSearch, LatticeWithPairsExactlyAtTheRadius) {
  // Spacing 0.5 and radius 1.0: pairs two spacings apart sit exactly on the radius and are
  // excluded by both ("strictly closer"): an interior point keeps its 8 nearest, not the 4 at
  // two spacings.
  const auto points = lattice_cloud(30, 20, 0.5, {0.25, 0.25});
  expect_same_as_brute_force(points, points.size(), 1.0);
  const NeighbourList list = find_neighbours(points, points.size(), 1.0, 1);
  const std::size_t interior = 10 * 30 + 15;
  EXPECT_EQ(list.offsets[interior + 1] - list.offsets[interior], 8u);
}

TEST(NeighbourSearch, DefaultSupportOnTheLattice) {
  // h = 1.2 dp, support 2h = 2.4 dp: an interior lattice particle has 20 neighbours
  // (all lattice offsets (i, j) != 0 with i^2 + j^2 < 5.76).
  const auto points = lattice_cloud(25, 25, 0.5, {0.0, 0.0});
  expect_same_as_brute_force(points, points.size(), 2.4 * 0.5);
  const NeighbourList list = find_neighbours(points, points.size(), 2.4 * 0.5, 2);
  const std::size_t centre = 12 * 25 + 12;
  EXPECT_EQ(list.offsets[centre + 1] - list.offsets[centre], 20u);
}

TEST(NeighbourSearch, AfterParticlesMove) {
  auto points = lattice_cloud(40, 30, 0.5, {0.0, 0.0});
  std::mt19937 random(5);
  std::normal_distribution<double> jitter(0.0, 0.2);
  for (int round = 0; round < 3; ++round) {
    for (Vec2& p : points) p += Vec2(jitter(random) + 0.3, jitter(random));  // drift and mix
    expect_same_as_brute_force(points, points.size(), 1.2);
  }
}

TEST(NeighbourSearch, FewerQueriesThanPoints) {
  // Ghost images are searched among but not queried: the first `queries` points only.
  const auto points = random_cloud(1500, {0.0, 0.0}, {15.0, 10.0}, 3);
  expect_same_as_brute_force(points, 1000, 1.2);
  expect_same_as_brute_force(points, 1, 1.2);
}

TEST(NeighbourSearch, ClusteredAndDegenerateClouds) {
  // Everything in one cell, a single line of points, coincident points.
  expect_same_as_brute_force(random_cloud(300, {5.0, 5.0}, {5.5, 5.5}, 9), 300, 1.2);
  expect_same_as_brute_force(lattice_cloud(200, 1, 0.3, {-3.0, 1.0}), 200, 1.2);
  std::vector<Vec2> twins(10, Vec2(1.0, 2.0));
  twins.emplace_back(1.0, 2.5);
  expect_same_as_brute_force(twins, twins.size(), 1.2);
  const NeighbourList list = find_neighbours(twins, twins.size(), 1.2, 1);
  EXPECT_EQ(list.offsets[1] - list.offsets[0], 10u);  // 9 twins + the near point, never itself
}

TEST(NeighbourSearch, ListsAreSortedSymmetricAndExcludeSelf) {
  const auto points = random_cloud(1000, {0.0, 0.0}, {10.0, 10.0}, 21);
  const NeighbourList list = find_neighbours(points, points.size(), 1.0, 2);
  for (std::size_t i = 0; i < list.query_count(); ++i) {
    const auto first = list.indices.begin() + list.offsets[i];
    const auto last = list.indices.begin() + list.offsets[i + 1];
    EXPECT_TRUE(std::is_sorted(first, last));
    EXPECT_EQ(std::find(first, last, i), last);
    for (auto it = first; it != last; ++it) {
      const auto j = *it;
      const auto jf = list.indices.begin() + list.offsets[j];
      const auto jl = list.indices.begin() + list.offsets[j + 1];
      EXPECT_TRUE(std::binary_search(jf, jl, static_cast<std::uint32_t>(i)));
    }
  }
}

TEST(NeighbourSearch, EmptyInputs) {
  EXPECT_EQ(find_neighbours({}, 0, 1.0, 1).pair_count(), 0u);
  const NeighbourList none = find_neighbours({Vec2(0, 0)}, 0, 1.0, 1);
  EXPECT_EQ(none.query_count(), 0u);
}

}  // namespace
}  // namespace slopesph
