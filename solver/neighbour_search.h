// Neighbour search: a cell-linked list (cells of the search radius, particles counting-sorted into
// them) that builds a compressed neighbour list in O(N). Knows nothing about physics.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "solver/scenario.h"

namespace slopesph {

// Neighbours of query particle i are indices[offsets[i] .. offsets[i+1]), ascending, self excluded.
// Each pair of queries appears twice, (i, j) and (j, i); `upper` and `mirror` let pair loops visit
// it once: entries [offsets[i], upper[i]) have j < i, entries [upper[i], offsets[i+1]) have j > i,
// and mirror[k] is the entry (j, i) of entry k = (i, j), or kNoMirror when j is not a query.
struct NeighbourList {
  static constexpr std::uint32_t kNoMirror = 0xffffffffu;

  std::vector<std::uint32_t> offsets;
  std::vector<std::uint32_t> indices;
  std::vector<std::uint32_t> upper;
  std::vector<std::uint32_t> mirror;

  std::size_t query_count() const { return offsets.empty() ? 0 : offsets.size() - 1; }
  std::size_t pair_count() const { return indices.size(); }
};

// Neighbours within `radius` (strictly closer) of each of the first `query_count` points, searched
// among all points. `threads` OpenMP threads; the result does not depend on it.
NeighbourList find_neighbours(const std::vector<Vec2>& points, std::size_t query_count,
                              double radius, int threads);

// Largest j - i over listed pairs i < j with both i and j below `receivers`, at least 1. Pair
// loops that add to both ends cut [0, receivers) into blocks of at least this size, so that a
// pair reaches at most the next block (forces.h, csph.h).
std::size_t pair_index_span(const NeighbourList& list, std::size_t receivers);

// Zeroes what block [first, end) of such a loop accumulates into, just before it runs: its own
// `same` range, the `next` range of the following block, and `next` of block 0 (no block feeds it).
template <typename Value, typename Zero>
void clear_block(std::vector<Value>& same, std::vector<Value>& next, std::size_t first,
                 std::size_t end, std::size_t block, std::size_t receivers, const Zero& zero) {
  std::fill(same.begin() + static_cast<long>(first), same.begin() + static_cast<long>(end), zero);
  const std::size_t next_end = std::min(end + block, receivers);
  std::fill(next.begin() + static_cast<long>(first == 0 ? 0 : end),
            next.begin() + static_cast<long>(next_end), zero);
}

// O(N^2) reference for tests.
NeighbourList find_neighbours_brute_force(const std::vector<Vec2>& points, std::size_t query_count,
                                          double radius);

}  // namespace slopesph
