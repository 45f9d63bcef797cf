#include "solver/neighbour_search.h"

#include "solver/internal/half_pairs.h"

#include <algorithm>
#include <cmath>

namespace slopesph {

namespace {

// Points counting-sorted into square cells of side `radius`: the neighbours of a point lie in
// its own cell and the eight around it.
class CellGrid {
 public:
  CellGrid(const std::vector<Vec2>& points, double radius) : inv_cell_(1.0 / radius) {
    origin_ = points.front();
    Vec2 top = points.front();
    for (const Vec2& p : points) {
      origin_ = origin_.cwiseMin(p);
      top = top.cwiseMax(p);
    }
    columns_ = cell_coordinate(top.x() - origin_.x()) + 1;
    rows_ = cell_coordinate(top.y() - origin_.y()) + 1;
    start_.assign(static_cast<std::size_t>(columns_ * rows_) + 1, 0);
    std::vector<long> cell_of(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
      cell_of[i] = cell_index(points[i]);
      ++start_[static_cast<std::size_t>(cell_of[i]) + 1];
    }
    for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
    members_.resize(points.size());
    std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < points.size(); ++i)
      members_[fill[static_cast<std::size_t>(cell_of[i])]++] = static_cast<std::uint32_t>(i);
  }

  template <typename Visit>
  void for_each_candidate(const Vec2& p, Visit&& visit) const {
    const long cx = cell_coordinate(p.x() - origin_.x());
    const long cy = cell_coordinate(p.y() - origin_.y());
    for (long y = std::max(cy - 1, 0L); y <= std::min(cy + 1, rows_ - 1); ++y) {
      for (long x = std::max(cx - 1, 0L); x <= std::min(cx + 1, columns_ - 1); ++x) {
        const auto c = static_cast<std::size_t>(y * columns_ + x);
        for (std::uint32_t k = start_[c]; k < start_[c + 1]; ++k) visit(members_[k]);
      }
    }
  }

 private:
  long cell_coordinate(double offset) const {
    return static_cast<long>(std::floor(offset * inv_cell_));
  }
  long cell_index(const Vec2& p) const {
    return cell_coordinate(p.y() - origin_.y()) * columns_ + cell_coordinate(p.x() - origin_.x());
  }

  double inv_cell_;
  Vec2 origin_;
  long columns_ = 0, rows_ = 0;
  std::vector<std::uint32_t> start_;
  std::vector<std::uint32_t> members_;
};

// Fills `upper` from the ascending per-query lists.
void find_upper(NeighbourList& list, std::size_t query_count, int threads) {
  list.upper.resize(query_count);
  const auto queries = static_cast<long>(query_count);
  const std::uint32_t* indices = list.indices.data();
#pragma omp parallel for num_threads(threads) schedule(static)
  for (long q = 0; q < queries; ++q) {
    const auto i = static_cast<std::uint32_t>(q);
    const std::uint32_t* begin = indices + list.offsets[i];
    const std::uint32_t* end = indices + list.offsets[i + 1];
    list.upper[i] = static_cast<std::uint32_t>(std::upper_bound(begin, end, i) - indices);
  }
}

}  // namespace

// Two passes over the cells (count, then fill in place) instead of one growing vector per
// query: no per-query allocation, and the peak memory is the list itself.
NeighbourList find_neighbours(const std::vector<Vec2>& points, std::size_t query_count,
                              double radius, int threads, std::size_t lower_from) {
  NeighbourList list;
  list.lower_from = std::min(lower_from, query_count);
  list.offsets.assign(query_count + 1, 0);
  if (points.empty() || query_count == 0) return list;
  const CellGrid grid(points, radius);
  const double r2 = radius * radius;
  const auto queries = static_cast<long>(query_count);
  auto visit_neighbours = [&](std::size_t i, auto&& take) {
    grid.for_each_candidate(points[i], [&](std::uint32_t j) {
      const bool listed = j > i || (j < i && i >= list.lower_from);
      if (listed && (points[j] - points[i]).squaredNorm() < r2) take(j);
    });
  };
#pragma omp parallel for num_threads(threads) schedule(static)
  for (long q = 0; q < queries; ++q) {
    const auto i = static_cast<std::size_t>(q);
    std::uint32_t count = 0;
    visit_neighbours(i, [&](std::uint32_t) { ++count; });
    list.offsets[i + 1] = count;
  }
  for (std::size_t i = 0; i < query_count; ++i) list.offsets[i + 1] += list.offsets[i];
  list.indices.resize(list.offsets.back());
#pragma omp parallel for num_threads(threads) schedule(static)
  for (long q = 0; q < queries; ++q) {
    const auto i = static_cast<std::size_t>(q);
    std::uint32_t* out = list.indices.data() + list.offsets[i];
    std::uint32_t* begin = out;
    visit_neighbours(i, [&](std::uint32_t j) { *out++ = j; });
    std::sort(begin, out);
  }
  find_upper(list, query_count, threads);
  list.span_receivers = list.lower_from > 0 ? list.lower_from : query_count;
  list.span = pair_index_span(list, list.span_receivers);
  if (list.lower_from > 0) list.groups = group_schedule(list, list.span_receivers, list.span);
  return list;
}

std::size_t pair_index_span(const NeighbourList& list, std::size_t receivers) {
  std::size_t span = 1;
  for (std::size_t i = 0; i < std::min(receivers, list.query_count()); ++i) {
    for (std::uint32_t k = list.offsets[i + 1]; k > list.upper[i]; --k) {
      const std::uint32_t j = list.indices[k - 1];
      if (j >= receivers) continue;
      span = std::max<std::size_t>(span, j - i);
      break;  // ascending: the first receiver from the end is the farthest
    }
  }
  return span;
}

NeighbourList find_neighbours_brute_force(const std::vector<Vec2>& points, std::size_t query_count,
                                          double radius) {
  NeighbourList list;
  list.offsets.assign(query_count + 1, 0);
  for (std::size_t i = 0; i < query_count; ++i) {
    for (std::size_t j = 0; j < points.size(); ++j) {
      if (j != i && (points[j] - points[i]).squaredNorm() < radius * radius)
        list.indices.push_back(static_cast<std::uint32_t>(j));
    }
    list.offsets[i + 1] = static_cast<std::uint32_t>(list.indices.size());
  }
  find_upper(list, query_count, 1);
  return list;
}

}  // namespace slopesph
