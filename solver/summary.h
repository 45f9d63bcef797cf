// Engineering summary of a finished run: what a geotechnical engineer reads first.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "solver/scenario.h"

namespace slopesph {

struct GravityEquilibrium {
  double kinetic_energy = 0.0;        // J/m at the end of loading (before the reset)
  double kinetic_energy_ratio = 0.0;  // kinetic energy / work of gravity at the end of loading, -
  double damping_dissipated = 0.0;    // J/m dissipated by the loading damping (seed eq. 19)
  double max_velocity = 0.0;          // m/s at the end of loading
  // soil particles that reached their peak strength during loading: the plastic zone of the
  // initial state (on residual strength since, the seed's drop; counted in failed_particles too)
  long yielded_particles = 0;
  long steps = 0;
};

// Something a user must know before trusting the figures: a stable code a pipeline can match and
// a sentence for a person.
struct Warning {
  std::string code;     // e.g. "energy_balance", "csph_fallbacks", "near_instability"
  std::string message;  // says what was measured and what it means
};

// The energy budget over the shaking stage (observer.h Energies), J/m.
struct EnergyBudget {
  double work_in = 0.0;  // gravity + base + artificial stress + boundary + base dashpot work
  double artificial_stress_work = 0.0;  // the artificial stress's part of work_in
  // a compliant base's part of work_in (observer.h Energies::base_dashpot_work): minus the energy
  // radiated into the half-space; 0 on a rigid base
  double base_dashpot_work = 0.0;
  double stored = 0.0;        // change of kinetic + strain energy
  double dissipated = 0.0;    // Rayleigh + viscosity + plastic
  // the largest |work_in - (stored + dissipated)| over the shaking / the largest energy that
  // moved (trust.h BalanceTracker), -
  double balance_error = 0.0;
  double loading_damping = 0.0;  // J/m dissipated by the gravity-loading damping (seed eq. 19)
};

// The closed-form answers beside the SPH result, filled by the results layer (stability/ and
// newmark/, not the solver): NaN when not computed or not found.
struct LimitEquilibriumAnswers {
  double factor_of_safety = std::numeric_limits<double>::quiet_NaN();  // static, Bishop
  double yield_coefficient = std::numeric_limits<double>::quiet_NaN();  // k_y, -
  Vec2 circle_centre = Vec2::Constant(std::numeric_limits<double>::quiet_NaN());  // m
  double circle_radius = std::numeric_limits<double>::quiet_NaN();                // m
  // m, the Newmark (1965) rigid block of k_y under the scenario's motion, downslope
  double newmark_displacement = std::numeric_limits<double>::quiet_NaN();
  // Spencer's method (stability/spencer.h): NaN where it has no solution
  double spencer_factor_of_safety = std::numeric_limits<double>::quiet_NaN();  // its critical
  double spencer_interslice_angle = std::numeric_limits<double>::quiet_NaN();  // rad, theta there
  double spencer_yield_coefficient = std::numeric_limits<double>::quiet_NaN();  // its k_y, -
};

// One trial of a strength-reduction run (solver/strength_reduction.h).
struct StrengthTrial {
  enum class Outcome { stood, failed, diverged };
  double factor = 0.0;  // F, strengths divided by it
  Outcome outcome = Outcome::stood;
  // m, the crest's displacement during the hold: the failure criterion's value (for a diverged
  // trial, as far as it got)
  double hold_displacement = 0.0;
  double crest_displacement = 0.0;  // m, |u| of the crest at the end, since loading began
  double max_plastic_strain = 0.0;  // -, at the end (0 for a diverged trial)
  long steps = 0;
  bool failed() const { return outcome != Outcome::stood; }
};
const char* outcome_name(StrengthTrial::Outcome outcome);  // "stood", "failed", "diverged"

// The answer of a strength-reduction run; `present` only in that analysis.
struct StrengthReductionAnswer {
  bool present = false;
  // The midpoint of the last bracket [stable_factor, failed_factor]; NaN when the search range
  // did not bracket it (lowest_factor failed, or highest_factor stood)
  double factor_of_safety = std::numeric_limits<double>::quiet_NaN();
  double stable_factor = std::numeric_limits<double>::quiet_NaN();  // largest F that stood
  double failed_factor = std::numeric_limits<double>::quiet_NaN();  // smallest F that failed
  bool bracketed = false;
  std::vector<StrengthTrial> trials;  // in the order run
};

// A span of heights, m: [bottom, top]; both NaN when empty.
struct HeightRange {
  double bottom = std::numeric_limits<double>::quiet_NaN();
  double top = std::numeric_limits<double>::quiet_NaN();
  bool empty() const { return !(bottom <= top); }
};

// Soil whose accumulated plastic shear strain exceeds a threshold.
struct ShearedSoil {
  long particles = 0;
  double area = 0.0;  // m^2, particles x dp^2
};

struct Summary {
  double crest_displacement_x = 0.0;    // m, permanent horizontal displacement of the crest monitor
  double crest_displacement_y = 0.0;    // m, permanent vertical displacement (settlement negative)
  double crest_displacement = 0.0;      // m, magnitude
  // m: where the crest figures are read, the initial position of the soil particle that started
  // nearest the crest edge (a polygon's highest vertex), the `crest_edge` landmark
  Vec2 crest_point = Vec2::Zero();
  double max_displacement = 0.0;        // m, largest |u| of any soil particle
  double displaced_area = 0.0;          // m^2, area of soil with |u| above the threshold
  double displacement_threshold = 0.0;  // m, the threshold used
  double runout_distance =
      0.0;  // m, how far displaced soil travelled past the toe, toward the face
  bool slip_surface_formed = false;  // a connected band of plastic shear crosses the slope
  // m, positions at the start of shaking: the slip surface along that band, from its exit of
  // lower x to the other (summary_builder.h slip_surface_polyline); empty when none formed
  std::vector<Vec2> slip_surface;
  // m: its first and last points, where the band comes out on the soil's outline (the free
  // surface, or a side wall), the one of lower x first; NaN when none formed
  Vec2 slip_surface_exits[2] = {Vec2::Constant(std::numeric_limits<double>::quiet_NaN()),
                                Vec2::Constant(std::numeric_limits<double>::quiet_NaN())};
  // m, the smallest distance from slip_surface to a side wall (domain.h); NaN when none formed
  double slip_surface_wall_clearance = std::numeric_limits<double>::quiet_NaN();
  double max_plastic_strain = 0.0;  // accumulated plastic shear strain, -
  ShearedSoil sheared_1pct;         // plastic shear strain above 1 % (kShearedStrainLow)
  ShearedSoil sheared_10pct;        // above 10 % (kShearedStrainHigh)
  // particles that reached peak strength at least once (on residual strength since): the seed's
  // drop at first yield, so it counts yielding, not failure; sheared_* say how far it went
  long failed_particles = 0;
  // Per side (0 left, 1 right): the heights over which the free-field column, the level ground
  // beside the slope, reached its strength during the shaking (its cells' extent); the coupled
  // column of free-field sides, the watched one beside rollers (free_field.h watch). Empty where
  // it stayed elastic, on a side without soil at its wall, and with periodic sides. Where it is
  // not empty the ground fails in the free field: the motion exceeds what level ground of this
  // soil can carry.
  HeightRange free_field_failure[2];
  GravityEquilibrium gravity;
  LimitEquilibriumAnswers limit_equilibrium;
  // analysis "strength_reduction": its answer; the figures above are then those of the failing
  // trial nearest the limit state (strength_reduction.h), displacements since loading began
  StrengthReductionAnswer strength_reduction;
  long steps = 0;               // total time steps, gravity + shaking
  double simulated_time = 0.0;  // s of shaking simulated
  long csph_fallbacks = 0;      // particle-steps whose CSPH matrix was near-singular
  // rad/s, the last measured highest frequency of the elastic operator (highest_frequency.h),
  // which set the damped step limit; 0 when nothing was measured (no stiffness damping, no soil)
  double highest_frequency = 0.0;
  EnergyBudget energy;
  std::vector<Warning> warnings;  // empty when nothing calls for caution
};

}  // namespace slopesph
