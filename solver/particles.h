// Particle state, structure of arrays. Layout: soil [0, soil), base [soil, real), side-wall ghosts
// [real, size). Velocities and displacements are relative to the rigid base (the base frame).
#pragma once

#include <cstdint>
#include <vector>

#include "solver/observer.h"
#include "solver/scenario.h"
#include "solver/stress.h"

namespace slopesph {

// The CSPH correction of a particle's kernel gradients (seed eq. 5 in matrix form), symmetric:
// C_i = M_i^-1 with the volume-weighted moment matrix M_i = sum_j V_j (x_j - x_i) (x) grad_i W_ij
// (V = m / rho), so that the corrected gradient of pair (i, j) is C_i grad_i W_ij and C ~ I with
// full support (csph.h). The velocity gradient and the momentum equation use the same C: the
// discrete operators are adjoint and the internal forces do exactly the work the stresses absorb
// (forces.h). Dimensionless.
struct GradientCorrection {
  double xx = 0.0, xy = 0.0, yy = 0.0;
};

// The correction of a particle with no usable moment matrix: the plain kernel gradient, I.
inline GradientCorrection uncorrected() { return {1.0, 0.0, 1.0}; }

struct Particles {
  std::size_t soil = 0;  // soil particles
  std::size_t real = 0;  // soil + base

  std::vector<Vec2> position;      // m
  std::vector<Vec2> velocity;      // m/s
  std::vector<Vec2> acceleration;  // m/s^2, relative, at the last force evaluation
  std::vector<Vec2>
      internal_acceleration;              // m/s^2, stress-divergence part (Rayleigh stiffness term)
  std::vector<Vec2> displacement;         // m
  std::vector<double> density;            // kg/m^3
  std::vector<double> mass;               // kg per m of thickness
  // Pa. The effective stress sigma' = sigma + u I (solver/pore_pressure.h), which Hooke's law and
  // Mohr-Coulomb act on; the total stress, what the momentum equation takes, is sigma' - u I.
  // Without a water table (u = 0) the two are one.
  std::vector<Stress> stress;
  // Pa, u >= 0: the pore pressure at the particle's position (assign_pore_pressures), as of the
  // last force evaluation; ghosts copy their source's.
  std::vector<double> pore_pressure;
  std::vector<Stress> artificial_stress;  // R of Gray et al. (2001), Pa m^6/kg^2 (already / rho^2)
  // Of the last stress update (soil; csph.h), I for the base, mirrored for ghosts.
  std::vector<GradientCorrection> correction;
  std::vector<double> plastic_strain;     // accumulated plastic shear strain since shaking, -
  std::vector<double> plastic_history;    // the same since the start of the run (softening), -
  std::vector<std::uint8_t> failed;       // on residual strength
  std::vector<std::uint8_t> side_fixed;   // horizontal velocity held at zero (side boundaries)
  // Index into Scenario::materials of soil and base particles, [0, real): fixed for the run; a
  // ghost's is its source's (ghost_source).
  std::vector<MaterialIndex> material;

  // Ghost particle k = real + g is an image of ghost_source[g]: mirrored across the wall at
  // x = ghost_offset[g] (roller sides), or shifted by ghost_offset[g] (periodic sides).
  std::vector<std::uint32_t> ghost_source;
  std::vector<double> ghost_offset;
  bool mirror_ghosts = true;
  // Free-field sides while shaking (free_field.h): the ghosts beyond a free-field wall carry the
  // free field's velocity and stress rather than their source's mirrored, so the momentum loop
  // reads each ghost's own state.
  bool free_field_ghosts = false;

  std::size_t size() const { return position.size(); }
  bool is_soil(std::size_t i) const { return i < soil; }
};

// Sizes every per-particle array to n; new vector entries start at zero (Eigen's default
// constructor leaves them uninitialised).
void resize_particles(Particles& p, std::size_t n);

// Builds the soil lattice inside the scenario's polygon and the base layers under it.
Particles build_particles(const Scenario& scenario);

// Static table for observers (soil and base; ghosts are internal).
ParticleTable particle_table(const Particles& particles, const Scenario& scenario);

}  // namespace slopesph
