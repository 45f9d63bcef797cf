#include "solver/trust.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace slopesph {

EnergyBudget energy_budget(const Energies& start, const Energies& now, double loading_damping) {
  EnergyBudget b;
  b.artificial_stress_work = now.artificial_stress_work - start.artificial_stress_work;
  b.work_in = (now.gravity_work - start.gravity_work) + (now.base_work - start.base_work) +
              b.artificial_stress_work + (now.boundary_work - start.boundary_work);
  b.stored = (now.kinetic + now.strain) - (start.kinetic + start.strain);
  b.dissipated = (now.rayleigh - start.rayleigh) + (now.viscosity - start.viscosity) +
                 (now.plastic - start.plastic);
  b.loading_damping = loading_damping;
  return b;
}

void BalanceTracker::add(const Energies& now) {
  const EnergyBudget b = energy_budget(start_, now, 0.0);
  largest_residual_ = std::max(largest_residual_, std::abs(b.work_in - b.stored - b.dissipated));
  largest_scale_ =
      std::max({largest_scale_, std::abs(b.work_in), std::abs(b.stored) + b.dissipated});
}

double BalanceTracker::error() const {
  const double scale = std::max(largest_scale_, 1e-6 * (start_.kinetic + start_.strain));
  return scale > 0.0 ? largest_residual_ / scale : 0.0;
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
