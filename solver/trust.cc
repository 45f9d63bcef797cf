#include "solver/trust.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace slopesph {

EnergyBudget energy_budget(const Energies& start, const Energies& end, double loading_damping) {
  EnergyBudget b;
  b.work_in = (end.gravity_work - start.gravity_work) + (end.base_work - start.base_work) +
              (end.artificial_stress_work - start.artificial_stress_work) +
              (end.boundary_work - start.boundary_work);
  b.artificial_stress_work = end.artificial_stress_work - start.artificial_stress_work;
  b.stored = (end.kinetic + end.strain) - (start.kinetic + start.strain);
  b.dissipated = (end.rayleigh - start.rayleigh) + (end.viscosity - start.viscosity) +
                 (end.plastic - start.plastic);
  const double scale = std::max({std::abs(b.work_in), std::abs(b.stored) + b.dissipated,
                                 1e-6 * (start.kinetic + start.strain)});
  b.balance_error = scale > 0.0 ? std::abs(b.work_in - b.stored - b.dissipated) / scale : 0.0;
  b.loading_damping = loading_damping;
  return b;
}

namespace {

std::string percent(double fraction) {
  std::ostringstream s;
  s.precision(3);
  s << 100.0 * fraction << " %";
  return s.str();
}

}  // namespace

std::vector<Warning> trust_warnings(const Summary& s, const Scenario& scenario,
                                    std::size_t soil_particles) {
  std::vector<Warning> warnings;
  const EnergyBudget& e = s.energy;
  if (!(e.balance_error <= kEnergyWarningError))  // NaN warns too
    warnings.push_back({"energy_balance",
                        "the energy budget misses by " + percent(e.balance_error) +
                            " of the energy that moved (work in " + std::to_string(e.work_in) +
                            " J/m against " + std::to_string(e.stored + e.dissipated) +
                            " J/m stored and dissipated): the time step or the spacing is too "
                            "coarse for this motion, or the run is near instability"});
  const double physical_work = std::abs(e.work_in);
  const double artificial = std::abs(e.artificial_stress_work);
  if (scenario.artificial_stress.enabled && physical_work > 0.0 &&
      artificial > kArtificialWorkShare * physical_work)
    warnings.push_back({"artificial_stress_work",
                        "the artificial stress (a numerical device against tensile instability) "
                        "did " + percent(artificial / physical_work) +
                            " of the work put in: the results depend on it"});
  const double particle_steps =
      static_cast<double>(s.steps) * static_cast<double>(soil_particles);
  if (particle_steps > 0.0 &&
      static_cast<double>(s.csph_fallbacks) > kFallbackShare * particle_steps)
    warnings.push_back({"csph_fallbacks",
                        std::to_string(s.csph_fallbacks) +
                            " particle-steps used the uncorrected SPH gradient (isolated or "
                            "one-sided particles, e.g. debris): gradients there are less "
                            "accurate"});
  if (s.gravity.kinetic_energy_ratio > kEquilibriumRatio)
    warnings.push_back({"gravity_equilibrium",
                        "gravity loading ended with kinetic energy " +
                            percent(s.gravity.kinetic_energy_ratio) +
                            " of the work of gravity: the initial stress is not in "
                            "equilibrium; lengthen gravity_loading.duration_s"});
  return warnings;
}

}  // namespace slopesph
