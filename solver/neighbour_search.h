// Neighbour search: a cell-linked list (cells of the search radius, particles counting-sorted into
// them) that builds a compressed neighbour list in O(N). Knows nothing about physics.
#pragma once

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

// O(N^2) reference for tests.
NeighbourList find_neighbours_brute_force(const std::vector<Vec2>& points, std::size_t query_count,
                                          double radius);

}  // namespace slopesph
