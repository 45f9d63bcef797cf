// Each soil particle's stress update of a step, after the CSPH sums: corrected velocity gradient
// (seed eq. 5), continuity, Jaumann rotation and Hooke increment, the Mohr-Coulomb check with the
// peak -> residual strength drop (seed eq. 17, MohrCoulomb::return_map for the particles that
// yield), and the artificial stress of Gray et al. (2001). Eight particles at a time, one lane
// each: the elastic update is one vector formula, and only a particle whose trial stress is
// outside its surface runs the scalar return. A group whose particles are not all of one material
// (at a layer's boundary) is updated one particle at a time, with the same formulas.
#pragma once

#include <cstddef>
#include <vector>

#include "solver/forces.h"
#include "solver/materials.h"
#include "solver/particles.h"

namespace slopesph {

// Each particle's soil is soils[material[i]] (materials.h).
struct StressModel {
  const std::vector<SoilModel>& soils;
  const std::vector<MaterialIndex>& material;
  double artificial_coefficient;  // epsilon of Gray et al. (2001), -
};

// The stiffness-proportional damping stress of the shaking (damping.h): each particle's
// constitutive stress rate of the step times its weight beta_i (internal/damping_terms.h). It
// rides in the particle's momentum columns with its stress, T = (sigma + sigma_d) C, so the one
// momentum loop gives the divergence of both (forces.h); its power V_i sigma_d,i : L_i goes to
// `power` (W/m per particle, sized to the soil), from which the budget takes its work (by the
// conjugate identity, sum_i m_i v_i . a_d,i = -sum_i V_i sigma_d,i : L_i, forces.h).
struct DampingStress {
  double beta;                 // s, the scenario's stiffness-proportional coefficient
  std::vector<double>& power;  // W/m, V sigma_d : L of each soil particle
};

// Particles per group of the update. A caller splitting the soil between threads cuts it at
// multiples of this, so that which particles form a group, and so every result, depends on the
// particle order alone.
constexpr std::size_t kStressGroup = 8;

// Updates density, stress, failure flag, plastic strain, plastic work (J/m, added to plastic_work)
// and artificial stress of the soil particles [begin, end) over a step dt, from the gradient sums
// in the scratch (accumulate_gradient_sums), and writes their momentum columns (sized by
// size_momentum_columns), the stress stage's product for the momentum loop (forces.h); begin a
// multiple of kStressGroup. Returns how many of them had a near-singular CSPH moment matrix
// (fallbacks).
// pore_work, when given (a water table), gains each particle's work of the pore pressure over
// the step, V u div(v) dt (J/m; Energies::pore_pressure_work). damping, when given, adds the
// damping stress to the soil's momentum columns and writes its power.
long update_stresses(Particles& p, const PairScratch& scratch, MomentumColumns& columns,
                     const StressModel& model, double dt,
                     std::size_t begin, std::size_t end, std::vector<double>& plastic_work,
                     std::vector<double>* pore_work = nullptr,
                     const DampingStress* damping = nullptr);

}  // namespace slopesph
