// Boundary conditions of seed Figure 2: a rigid base of fixed particles below the soil, and
// side boundaries whose horizontal displacement is fixed.
//  - Base particles stay at rest in the frame of the base and carry a stress. During gravity
//    loading it follows, with a lag (relax_base_stress), the extrapolation of the soil it
//    supports: a Shepard average (seed eq. 4) of the neighbouring soil stress plus the
//    hydrostatic increment of the body force over the distance (the solid analogue of Adami, Hu &
//    Adams 2012), so the soil next to the base feels no spurious traction jump (sph-solids.md).
//    During shaking it advances from the base's own strain rate (advance_base_stress), so that
//    the boundary does no work of its own.
//  - Side walls are roller walls: the lattice column next to each wall has v_x = 0, and particles
//    within the kernel support of a wall are mirrored across it as ghosts (x -> 2 x_w - x,
//    v_x -> -v_x, sigma_xy -> -sigma_xy), which completes the truncated kernel support.
//  - Periodic sides (level-ground checks): particles near one wall are imaged, unchanged, beyond
//    the other; nothing is constrained. Meant for small deformations (particles are not wrapped).
#pragma once

#include <vector>

#include "solver/domain.h"  // SideWalls, where the walls stand
#include "solver/materials.h"
#include "solver/kernel.h"
#include "solver/neighbour_search.h"
#include "solver/particles.h"

namespace slopesph {

// Recreates the ghost particles of every real particle closer than `range` to a wall.
void make_ghosts(Particles& p, const SideWalls& walls, double range);
// Copies the mirrored state of each ghost's source (call after any change of the sources).
void update_ghosts(Particles& p);

// Stress of each base particle from its soil neighbours (Shepard weights V_j W_bj; base queries
// must have full lists). `body` is the body force per unit mass
// (m/s^2) in the base frame; the lateral ratio K0 = nu / (1 - nu) of each soil neighbour's
// material spreads the vertical increment to sigma_xx and sigma_zz as in a laterally confined
// column.
void assign_base_stress(Particles& p, const NeighbourList& list, const CubicSplineKernel& kernel,
                        const Vec2& body, const std::vector<SoilModel>& soils, int threads);

// The geostatic stress of each base particle per unit gravity (Pa per m/s^2, indexed by particle;
// zero for soil): the weight of the soil lattice column above it, sum_j rho_j dp over the soil
// particles of its lattice column, and of that soil continued down to the base particle (rho of
// the lowest): the total sigma_yy = -g times that; the base carries the effective stress
// (pore_pressure.h), sigma'_yy = sigma_yy + u with the water table's u at the base particle, and
// sigma'_xx = sigma'_zz = K0 sigma'_yy with the lowest soil's K0, no shear. A function of the
// lattice and the water table alone (the starting positions).
std::vector<Stress> overburden_per_gravity(const Particles& p, double spacing,
                                           const std::vector<SoilModel>& soils,
                                           const WaterTable& water);

// Gravity loading's base: each base particle's stress takes the increment of its overburden at
// once, sigma_b += O_b dg (dg the step's change of gravity, O_b of overburden_per_gravity), and
// then relaxes toward the extrapolation of assign_base_stress over `relaxation` s:
// sigma_b += min(1, dt / relaxation) (extrapolated - sigma_b).
// Why: a base stress that is the extrapolation of the soil's at every step is a feedback that no
// energy defines; on layered ground, where a stiffness contrast meets a free face or a wall, it
// pumped a growing mode through gravity loading (KE 27 % of the work of gravity at its end with
// the seed's damping and viscosity; undamped elastic slopes moved metres). A base that does not
// follow the soil at all (the overburden alone, or the elastic base of shaking) leaves a stress
// mismatch under a slope's face that excites the lattice's odd-even mode. The overburden carries
// the load as it grows, with no feedback; the lagged extrapolation adds what the soil's actual
// stress differs from it (the spreading under a face) without feeding back at the growing modes'
// frequencies. `target` is working memory.
void relax_base_stress(Particles& p, const NeighbourList& list, const CubicSplineKernel& kernel,
                       const Vec2& body, const std::vector<SoilModel>& soils,
                       const std::vector<Stress>& overburden, double gravity_increment, double dt,
                       double relaxation, std::vector<Stress>& target, int threads);

// The base's velocity gradient L_b = sum_j V_j (v_j - v_b) (x) C_b g_bj with C_b = I (forces.h:
// the correction the momentum loop gives the base), over b's full neighbour list.
Eigen::Matrix2d base_velocity_gradient(const Particles& p, const NeighbourList& list,
                                       const CubicSplineKernel& kernel, std::size_t b);

// Advances each base particle's stress over dt from its own strain rate (Jaumann rotation and
// Hooke increment, kinematics.h), as if the base were soil held at rest; returns the base's
// stress power sum_b V_b sigma_b : L_b (W per m), the stress taken at mid-step. Why: the momentum
// equation's forces are -dP/dv of the stress power P of soil and base together (forces.h), so the
// base's term is work the soil does on the base's stress. A stress that follows the soil by
// extrapolation (assign_base_stress) is not a function of what the base's own strain did, and
// that work then goes nowhere: measured on an undamped elastic slope, it pumped a growing mode
// next to the base (unstable after 14 s at 2 m). A stress that follows Hooke stores it as elastic
// energy and gives it back, so the soil and the base exchange energy and create none. The base
// starts shaking with the extrapolated geostatic stress of gravity loading.
// With `damping_weight` w = beta / dt > 0 and `damping_stress` (one per base particle) it also
// writes the base's damping stress sigma_d = w (Hooke's increment), the constitutive rate
// without the Jaumann rotation as the soil's (damping.h), and returns its power
// sum_b V_b sigma_d,b : L_b >= 0, its term of the damping's work (forces.h).
struct BaseStressPower {
  double stress = 0.0;   // W/m
  double damping = 0.0;  // W/m
};
BaseStressPower advance_base_stress(Particles& p, const NeighbourList& list,
                                    const CubicSplineKernel& kernel,
                                    const std::vector<SoilModel>& soils, double dt, int threads,
                                    double damping_weight = 0.0,
                                    std::vector<Stress>* damping_stress = nullptr);

// Holds v_x = 0 (and a_x = 0) on soil particle i when it is on a side column.
inline void hold_on_side_wall(Particles& p, std::size_t i) {
  if (!p.side_fixed[i]) return;
  p.velocity[i].x() = 0.0;
  p.acceleration[i].x() = 0.0;
}

// Holds v_x = 0 (and a_x = 0) on the side columns.
void enforce_side_walls(Particles& p);

}  // namespace slopesph
