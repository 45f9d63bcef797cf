// The extent of the discrete model of seed Figure 2: where the roller side walls stand and where
// the rigid base begins, one rule for the lattice, the base, the walls and the side columns.
//
// The rule: the side walls stand at the outer edges of the lattice's first and last columns
// (geometry.h: polygon_lattice), dp/2 from their centres; the base rows lie under exactly those
// columns, their top at the lattice's bottom edge; the side-fixed particles are the soil of the
// first and last columns. Why: a mirror ghost completes the truncated kernel support only when the
// wall is where the lattice ends, so that the image of the last column lies dp beyond it, one
// lattice step (the mirror ghosts of boundaries.h). The polygon's bounding box is in general
// not a multiple of dp (a 40 deg face at 2 m: 107.67 m), and walls on the box left a gap of up to
// dp: the last column at 105 m saw its images 5.3 m away, past the 2h = 4.8 m kernel support, felt
// no wall and slid off the end of the base.
// The walls stay within dp/2 of the outline's extreme x: the lattice keeps a column when its centre
// lies inside the box.
#pragma once

#include <cmath>

#include "solver/geometry.h"
#include "solver/scenario.h"

namespace slopesph {

struct SideWalls {
  double left;   // m, x of the left wall
  double right;  // m, x of the right wall
};

struct ModelDomain {
  SideWalls walls;
  double base_top_y;  // m, top of the rigid base, the bottom edge of the lattice's lowest row
  double spacing;     // m, dp of the lattice
  // What stands at x = walls.left and walls.right: roller walls, free-field columns, or the seam
  // of a periodic model (the model repeats with period walls.right - walls.left).
  SideBoundary sides = SideBoundary::roller;
};

// A periodic model has no side to leave by: soil that crosses one seam re-enters at the other,
// as its image does (boundaries.h: make_ghosts). x in [left, right) after the call; y unchanged.
// One period at most: a step moves a particle by less than h (simulation_step.cc).
inline void wrap_into_period(Vec2& x, const SideWalls& walls) {
  const double width = walls.right - walls.left;
  if (x.x() >= walls.right) {
    x.x() -= width;
  } else if (x.x() < walls.left) {
    x.x() += width;
    // Just left of the left seam, x + width can round up to the right seam itself.
    if (x.x() >= walls.right) x.x() = std::nextafter(walls.right, walls.left);
  }
}

ModelDomain model_domain(const Polygon& polygon, double spacing);
ModelDomain model_domain(const Scenario& scenario);

// True on the first or last lattice column: its centres are dp/2 from a wall, the next column's
// 3 dp/2, so "closer than dp" tells them apart with dp/2 to spare for round-off. For a general
// polygon whose extreme x is a lone vertex, an outer column may hold no soil.
inline bool on_side_column(const ModelDomain& domain, double x) {
  return x - domain.walls.left < domain.spacing || domain.walls.right - x < domain.spacing;
}

}  // namespace slopesph
