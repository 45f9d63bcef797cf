// Several soils in one model (layered ground): which material each particle takes, and what the
// loops need of each material, computed once. A particle takes the material of the last zone
// (Scenario::material_zones) that contains the point it starts at, and materials[0] where none
// does; the base particles take the material of the soil particle nearest to them, whose stress
// they carry on (boundaries.h).
#pragma once

#include <vector>

#include "solver/elasticity.h"
#include "solver/mohr_coulomb.h"
#include "solver/scenario.h"

namespace slopesph {

// A material with its derived constants: Hooke's law, the Mohr-Coulomb model with its strength
// drop or softening (seed eq. 17), K0 for the base's geostatic stress and the P-wave speed.
struct SoilModel {
  ElasticConstants elastic;
  MohrCoulomb strength;
  double lateral_ratio;  // K0 = nu / (1 - nu), -
  double p_wave_speed;   // m/s
};

SoilModel soil_model(const Material& material);
std::vector<SoilModel> soil_models(const Scenario& scenario);

// Whether `point` (m) lies in the zone: inside its polygon, or bottom <= y < top.
bool zone_contains(const MaterialZone& zone, const Vec2& point);

// The index into scenario.material_zones of the zone that decides the material at `point` (m):
// the last that contains it; -1 where none does.
long zone_at(const Scenario& scenario, const Vec2& point);

// The index into scenario.materials of the material at `point` (m).
MaterialIndex material_at(const Scenario& scenario, const Vec2& point);

// The largest P-wave speed of the scenario's materials (m/s): the speed of the time step's CFL
// limit, of the instability guard and of the artificial viscosity (seed eq. 12's c).
double fastest_p_wave_speed(const Scenario& scenario);

}  // namespace slopesph
