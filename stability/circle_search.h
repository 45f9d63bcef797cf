// The search for the critical slip circle: the circle that minimises an objective (a factor of
// safety, or a yield coefficient) over the admissible circles of a soil section.
#pragma once

#include <functional>

#include "stability/slip_circle.h"

namespace slopesph::stability {

struct SearchOptions {
  // The coarse grid: centres over a rectangle above the slope, and for each centre, circles
  // tangent to horizontal lines evenly spaced from the rigid base up to the ground's top.
  int centre_columns = 24;
  int centre_rows = 16;
  int radii = 16;
  // Refinement: Nelder-Mead on (xc, yc, R) from each of the best grid circles with distinct
  // centres, restarted until a restart gains nothing.
  int refinement_starts = 3;
  double tolerance = 1e-3;  // m: stop when every vertex of the simplex is this close to the best
};

// The rectangle of trial centres, derived from the outline's extent: x over the whole section,
// y from half the relief above the lowest ground to 1.5 reliefs above the top (the relief: top
// minus lowest ground surface).
struct SearchRegion {
  double x_min, x_max, y_min, y_max;  // m, trial centres
  double base_y, top_y;               // m, the range of tangent depths
  double relief;                      // m, top minus lowest ground surface
};
SearchRegion search_region(const SoilSection& section);

struct SearchResult {
  SlipCircle circle;
  double value;  // the objective there; infinity when no circle was admissible
  long trials;   // circles evaluated
};

// objective: infinity for an inadmissible circle.
using CircleObjective = std::function<double(const SlipCircle&)>;
SearchResult find_critical_circle(const SearchRegion& region, const SearchOptions& options,
                                  const CircleObjective& objective);

}  // namespace slopesph::stability
