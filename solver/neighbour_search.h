// Neighbour search: a cell-linked list (cells of the search radius, particles counting-sorted into
// them) that builds a compressed neighbour list in O(N). Knows nothing about physics.
#pragma once

#include <cstdint>
#include <vector>

#include "solver/scenario.h"

namespace slopesph {

// Neighbours of query particle i are indices[offsets[i] .. offsets[i+1]), ascending, self excluded.
// Entries [offsets[i], upper[i]) have j < i, entries [upper[i], offsets[i+1]) have j > i. A full
// list holds each pair of queries twice, (i, j) and (j, i); a half list drops the entries j < i
// of the queries below `lower_from`, so that pair loops over them see each pair once, from its
// lower index, and the list costs half the memory.
struct NeighbourList {
  std::vector<std::uint32_t> offsets;
  std::vector<std::uint32_t> indices;
  std::vector<std::uint32_t> upper;
  std::size_t lower_from = 0;  // queries i >= lower_from also list their neighbours j < i
  // pair_index_span(*this, span_receivers), computed once when the list is built, with
  // span_receivers = lower_from for a half list and query_count for a full one.
  std::size_t span_receivers = 0, span = 1;
  // For each of the span_receivers, the entry count of the regular group of the half-pair loops
  // that starts there, or 0 (half_pairs.h, group_schedule); filled for half lists.
  std::vector<std::uint16_t> groups;

  std::size_t query_count() const { return offsets.empty() ? 0 : offsets.size() - 1; }
  std::size_t pair_count() const { return indices.size(); }
};

// Neighbours within `radius` (strictly closer) of each of the first `query_count` points, searched
// among all points: the full list, or the half list with `lower_from` < query_count. `threads`
// OpenMP threads; the result does not depend on it.
NeighbourList find_neighbours(const std::vector<Vec2>& points, std::size_t query_count,
                              double radius, int threads, std::size_t lower_from = 0);

// Largest j - i over listed pairs i < j with both i and j below `receivers`, at least 1. Pair
// loops that add to both ends cut [0, receivers) into blocks of at least this size, so that a
// pair reaches at most the next block (forces.h, csph.h).
std::size_t pair_index_span(const NeighbourList& list, std::size_t receivers);

// O(N^2) reference for tests.
NeighbourList find_neighbours_brute_force(const std::vector<Vec2>& points, std::size_t query_count,
                                          double radius);

}  // namespace slopesph
