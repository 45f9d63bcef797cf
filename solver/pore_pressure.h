// The pore water pressure of a water table (Scenario::water_table): drained, a given field of
// position and gravity, zero above the phreatic line and hydrostatic below it (or the head of
// seepage parallel to the line, WaterTable::Head). The soil particles carry the effective stress
// sigma' = sigma + u I (Terzaghi; compression negative, u positive in compression): Hooke's law
// and Mohr-Coulomb act on it (stress_update.h), and the momentum equation (seed eq. 7) takes the
// total stress sigma = sigma' - u I. During gravity loading u ramps with gravity, as the weight
// does, so that the effective stress builds from zero as it would in a drained deposit.
#pragma once

#include "solver/particles.h"
#include "solver/scenario.h"

namespace slopesph {

inline bool has_water_table(const Scenario& s) { return !s.water_table.vertices.empty(); }

// The line's height at x (m): linear between its vertices, held level beyond its ends;
// -infinity without a water table.
double phreatic_height(const WaterTable& water, double x);

// The pressure head at `point` (m of water, >= 0): u / (rho_w g).
double pressure_head(const WaterTable& water, const Vec2& point);

// The pore pressure at `point` (Pa, >= 0) under gravity g (m/s^2): rho_w g times the head.
inline double pore_pressure_at(const WaterTable& water, double gravity, const Vec2& point) {
  return water.water_density * gravity * pressure_head(water, point);
}

// The density a particle of material m starting at `point` takes: saturated below the line.
double density_at_start(const Material& m, const WaterTable& water, const Vec2& point);

// p.pore_pressure of the soil and base particles [0, real) at their current positions (base
// frame: the line moves with the base) under gravity g, and the ghosts' from their sources.
void assign_pore_pressures(Particles& p, const WaterTable& water, double gravity, int threads);

}  // namespace slopesph
