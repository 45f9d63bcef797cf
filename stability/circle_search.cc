#include "stability/circle_search.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "stability/nelder_mead.h"

namespace slopesph::stability {

namespace {

constexpr int kGroundSamples = 256;  // columns sampled for the lowest ground surface
constexpr long kMaxSimplexEvaluations = 2000;

double lowest_ground(const SoilSection& section, const BoundingBox& box) {
  double lowest = box.max.y();
  for (int i = 0; i < kGroundSamples; ++i) {
    const double x = box.min.x() + (i + 0.5) * (box.max.x() - box.min.x()) / kGroundSamples;
    const std::vector<Interval> column = soil_column(section, x);
    if (!column.empty()) lowest = std::min(lowest, column.back().top);
  }
  return lowest;
}

struct GridCircle {
  SlipCircle circle;
  double value;
};

double grid_step(double from, double to, int count) { return (to - from) / std::max(count - 1, 1); }

std::vector<GridCircle> evaluate_grid(const SearchRegion& region, const SearchOptions& options,
                                      const CircleObjective& objective) {
  const double dx = grid_step(region.x_min, region.x_max, options.centre_columns);
  const double dy = grid_step(region.y_min, region.y_max, options.centre_rows);
  const double depth_step = (region.top_y - region.base_y) / options.radii;
  std::vector<GridCircle> grid;
  for (int i = 0; i < options.centre_columns; ++i) {
    for (int j = 0; j < options.centre_rows; ++j) {
      const Vec2 centre(region.x_min + i * dx, region.y_min + j * dy);
      for (int k = 0; k < options.radii; ++k) {
        const double radius = centre.y() - (region.base_y + k * depth_step);
        if (radius <= 0.0) break;
        const SlipCircle circle{centre, radius};
        grid.push_back({circle, objective(circle)});
      }
    }
  }
  return grid;
}

// The best finite grid circles, no two with centres within one grid step of each other in both
// directions: starts in different valleys, if the objective has several.
std::vector<GridCircle> distinct_best(std::vector<GridCircle> grid, int count, double dx,
                                      double dy) {
  std::sort(grid.begin(), grid.end(),
            [](const GridCircle& a, const GridCircle& b) { return a.value < b.value; });
  std::vector<GridCircle> best;
  for (const GridCircle& candidate : grid) {
    if (static_cast<int>(best.size()) == count || !std::isfinite(candidate.value)) break;
    const bool near_one = std::any_of(best.begin(), best.end(), [&](const GridCircle& b) {
      return std::abs(b.circle.centre.x() - candidate.circle.centre.x()) <= 1.01 * dx &&
             std::abs(b.circle.centre.y() - candidate.circle.centre.y()) <= 1.01 * dy;
    });
    if (!near_one) best.push_back(candidate);
  }
  return best;
}

}  // namespace

SearchRegion search_region(const SoilSection& section) {
  const BoundingBox box = bounding_box(section.outline);
  const double low = lowest_ground(section, box);
  const double relief = std::max(box.max.y() - low, 1e-3 * (box.max.x() - box.min.x()));
  return {box.min.x(), box.max.x(), low + 0.5 * relief, box.max.y() + 1.5 * relief,
          box.min.y(), box.max.y(), relief};
}

SearchResult find_critical_circle(const SearchRegion& region, const SearchOptions& options,
                                  const CircleObjective& objective) {
  const std::vector<GridCircle> grid = evaluate_grid(region, options, objective);
  SearchResult result{{Vec2::Zero(), 0.0}, std::numeric_limits<double>::infinity(),
                      static_cast<long>(grid.size())};
  const double dx = grid_step(region.x_min, region.x_max, options.centre_columns);
  const double dy = grid_step(region.y_min, region.y_max, options.centre_rows);
  const double dr = (region.top_y - region.base_y) / options.radii;
  auto f = [&](const Point3& p) { return objective({Vec2(p[0], p[1]), p[2]}); };
  for (const GridCircle& start : distinct_best(grid, options.refinement_starts, dx, dy)) {
    Point3 point{start.circle.centre.x(), start.circle.centre.y(), start.circle.radius};
    double value = start.value;
    Point3 step{dx, dy, dr};
    // Restart from the minimum with smaller steps: a simplex can collapse early on a ridge.
    for (int restart = 0; restart < 4; ++restart) {
      const SimplexMinimum minimum =
          nelder_mead(f, point, step, options.tolerance, kMaxSimplexEvaluations);
      result.trials += minimum.evaluations;
      const bool gained = minimum.value < value - 1e-7 * std::abs(value);
      point = minimum.point;
      value = std::min(value, minimum.value);
      for (double& s : step) s *= 0.25;
      if (!gained && restart > 0) break;
    }
    if (value < result.value) result = {{Vec2(point[0], point[1]), point[2]}, value, result.trials};
  }
  return result;
}

}  // namespace slopesph::stability
