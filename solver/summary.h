// Engineering summary of a finished run: what a geotechnical engineer reads first.
#pragma once

#include <vector>

#include "solver/scenario.h"

namespace slopesph {

struct GravityEquilibrium {
  double kinetic_energy_ratio = 0.0;  // kinetic energy / work of gravity at the end of loading, -
  double max_velocity = 0.0;          // m/s at the end of loading
  long steps = 0;
};

struct Summary {
  double crest_displacement_x = 0.0;    // m, permanent horizontal displacement of the crest monitor
  double crest_displacement_y = 0.0;    // m, permanent vertical displacement (settlement negative)
  double crest_displacement = 0.0;      // m, magnitude
  double max_displacement = 0.0;        // m, largest |u| of any soil particle
  double displaced_area = 0.0;          // m^2, area of soil with |u| above the threshold
  double displacement_threshold = 0.0;  // m, the threshold used
  double runout_distance =
      0.0;  // m, how far displaced soil travelled past the toe, toward the face
  bool slip_surface_formed = false;  // a connected band of plastic shear crosses the slope
  double max_plastic_strain = 0.0;   // accumulated plastic shear strain, -
  long failed_particles = 0;         // particles on residual strength
  GravityEquilibrium gravity;
  long steps = 0;               // total time steps, gravity + shaking
  double simulated_time = 0.0;  // s of shaking simulated
  long csph_fallbacks = 0;      // particle-steps whose CSPH matrix was near-singular
  // rad/s, the last measured highest frequency of the elastic operator (highest_frequency.h),
  // which set the damped step limit; 0 when nothing was measured (no stiffness damping, no soil)
  double highest_frequency = 0.0;
};

}  // namespace slopesph
