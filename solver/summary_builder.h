// Builds the engineering summary (solver/summary.h) from the final particle state.
#pragma once

#include <vector>

#include "solver/particles.h"
#include "solver/summary.h"

namespace slopesph {

// Plastic shear strain above which a particle counts as part of a shear band.
constexpr double kShearBandStrain = 0.05;

// `start` holds the soil positions at the start of shaking, `smoothing_length` is h in m.
Summary summarize(const Particles& particles, const Scenario& scenario,
                  const std::vector<Vec2>& start, double smoothing_length);

// True when one connected band of sheared particles (plastic strain above kShearBandStrain,
// lattice neighbours within 1.5 spacings at the start of shaking) reaches the free surface at
// two points at least a quarter of the model width apart: a slip surface that crosses the slope.
bool slip_surface_formed(const std::vector<Vec2>& start, const std::vector<double>& plastic_strain,
                         const std::vector<bool>& on_surface, double spacing, double model_width);

}  // namespace slopesph
