// Boundary conditions of seed Figure 2: a rigid base of fixed particles below the soil, and
// side boundaries whose horizontal displacement is fixed.
//  - Base particles stay at rest in the frame of the base and carry a stress extrapolated from the
//    soil they support: a Shepard average (seed eq. 4) of the neighbouring soil stress plus the
//    hydrostatic increment of the body force over the distance (the solid analogue of Adami, Hu &
//    Adams 2012), so the soil next to the base feels no spurious traction jump (sph-solids.md).
//  - Side walls are roller walls: the lattice column next to each wall has v_x = 0, and particles
//    within the kernel support of a wall are mirrored across it as ghosts (x -> 2 x_w - x,
//    v_x -> -v_x, sigma_xy -> -sigma_xy), which completes the truncated kernel support.
//  - Periodic sides (level-ground checks): particles near one wall are imaged, unchanged, beyond
//    the other; nothing is constrained. Meant for small deformations (particles are not wrapped).
#pragma once

#include <vector>

#include "solver/kernel.h"
#include "solver/neighbour_search.h"
#include "solver/particles.h"

namespace slopesph {

struct SideWalls {
  double left;   // m, x of the left wall
  double right;  // m, x of the right wall
};

// Recreates the ghost particles of every real particle closer than `range` to a wall.
void make_ghosts(Particles& p, const SideWalls& walls, double range);
// Copies the mirrored state of each ghost's source (call after any change of the sources).
void update_ghosts(Particles& p);

// Stress of each base particle from its soil neighbours (Shepard weights V_j W_bj; base queries
// must have full lists). `body` is the body force per unit mass
// (m/s^2) in the base frame; `lateral_ratio` = nu / (1 - nu) spreads the vertical increment to
// sigma_xx and sigma_zz as in a laterally confined column.
void assign_base_stress(Particles& p, const NeighbourList& list, const CubicSplineKernel& kernel,
                        const Vec2& body, double lateral_ratio, int threads);

// Holds v_x = 0 (and a_x = 0) on soil particle i when it is on a side column.
inline void hold_on_side_wall(Particles& p, std::size_t i) {
  if (!p.side_fixed[i]) return;
  p.velocity[i].x() = 0.0;
  p.acceleration[i].x() = 0.0;
}

// Holds v_x = 0 (and a_x = 0) on the side columns.
void enforce_side_walls(Particles& p);

}  // namespace slopesph
