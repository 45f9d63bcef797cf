#include "server/results/strength_reduction_comparison.h"

#include <cmath>
#include <cstdio>
#include <string>

#include "stability/limit_equilibrium.h"

namespace slopesph::results {

namespace {

bool drops_strength(const Material& soil) {
  return soil.cohesion_residual < soil.cohesion_peak ||
         soil.friction_angle_residual < soil.friction_angle_peak;
}

// Bishop's factor of safety with the residual strength along the whole circle; NaN when no
// circle is admissible.
double bishop_at_residual(const Scenario& scenario) {
  Scenario residual = scenario;
  Material& soil = residual.materials[0];
  soil.cohesion_peak = soil.cohesion_residual;
  soil.friction_angle_peak = soil.friction_angle_residual;
  stability::LimitEquilibriumOptions options;
  options.seismic_coefficients.clear();
  options.spencer = false;  // one figure for the message: Bishop's, the bound the docs compare
  const stability::LimitEquilibriumResult result = stability::analyse(residual, options);
  return result.found ? result.critical.factor_of_safety : std::nan("");
}

std::string figure(const char* format, double value) {
  char text[48];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

}  // namespace

void compare_strength_reduction(const Scenario& scenario, double bishop_factor, Summary& summary) {
  const StrengthReductionAnswer& sph = summary.strength_reduction;
  if (!sph.present || !sph.bracketed || scenario.materials.size() != 1) return;
  const double difference = sph.factor_of_safety / bishop_factor - 1.0;
  if (!(std::abs(difference) > kAgreement)) return;
  const std::string against = "the SPH strength-reduction factor of safety " +
                              figure("%.3g", sph.factor_of_safety) + " is " +
                              figure("%.0f", std::abs(difference) * 100.0) + " % " +
                              (difference < 0.0 ? "below" : "above") + " Bishop's " +
                              figure("%.3g", bishop_factor) + " at peak strength";
  if (drops_strength(scenario.materials[0])) {
    summary.warnings.push_back(
        {"strength_reduction_progressive_failure",
         against + ": the soil drops to its residual strength where it first yields, so the "
                   "slope fails progressively before its peak strength acts along a whole "
                   "surface, which Bishop's method (one strength along the circle) cannot "
                   "represent; Bishop at residual strength gives " +
             figure("%.3g", bishop_at_residual(scenario)) +
             ". For a brittle soil the SPH figure is the one to use"});
    return;
  }
  summary.warnings.push_back(
      {"strength_reduction_disagrees",
       against + ", for a soil of one strength, where the two agree within a few per cent: "
                 "check the spacing (the lattice rounds the slope's outline) and "
                 "strength_reduction.failure_displacement_m"});
}

}  // namespace slopesph::results
