#include "solver/compliant_base.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "solver/domain.h"
#include "solver/elasticity.h"
#include "solver/geometry.h"
#include "solver/pore_pressure.h"

namespace slopesph {

Material half_space(const BaseBoundary& base, const Material& soil) {
  Material m = soil;
  if (std::isfinite(base.density)) m.density = base.density;
  if (std::isfinite(base.youngs_modulus)) m.youngs_modulus = base.youngs_modulus;
  if (std::isfinite(base.poisson_ratio)) m.poisson_ratio = base.poisson_ratio;
  return m;
}

bool stable_under(const BaseBoundary& base, const Material& soil) {
  const Material m = half_space(base, soil);
  return m.density * shear_wave_speed(m) >= soil.density * shear_wave_speed(soil) &&
         m.density * p_wave_speed(m) >= soil.density * p_wave_speed(soil);
}

CompliantBase::CompliantBase(const Scenario& scenario, const Particles& p) {
  if (scenario.base.type != BaseBoundary::Type::compliant || p.real == p.soil) return;
  const double dp = scenario.discretization.particle_spacing;
  double left = std::numeric_limits<double>::infinity();
  for (std::size_t b = p.soil; b < p.real; ++b) left = std::min(left, p.position[b].x());
  // Lattice columns lie one spacing apart: the column's number counts spacings from the first.
  std::map<long, std::uint32_t> numbered;
  column_of_.resize(p.real - p.soil);
  for (std::size_t b = p.soil; b < p.real; ++b) {
    const long key = std::lround((p.position[b].x() - left) / dp);
    auto [it, added] = numbered.emplace(key, static_cast<std::uint32_t>(numbered.size()));
    column_of_[b - p.soil] = it->second;
    if (!added) continue;
    // Z_c = dp rho_b (c_s, c_p): Lysmer & Kuhlemeyer (1969), per metre out of plane.
    // The soil as it sits on the base: saturated below a water table, so that a half-space
    // taking its density is not softer than it (stable_under).
    Material soil = scenario.materials[p.material[b]];
    soil.density = density_at_start(soil, scenario.water_table, p.position[b]);
    const Material m = half_space(scenario.base, soil);
    impedance_.emplace_back(dp * m.density * shear_wave_speed(m),
                            dp * m.density * p_wave_speed(m));
  }
  held_x_.assign(impedance_.size(), 0);
  if (scenario.discretization.side_boundary == SideBoundary::roller) {
    const ModelDomain domain = model_domain(soil_polygon(scenario.geometry), dp);
    for (std::size_t b = p.soil; b < p.real; ++b)
      if (on_side_column(domain, p.position[b].x())) held_x_[column_of_[b - p.soil]] = 1;
  }
  const std::size_t columns = impedance_.size();
  state_.force.assign(columns, Vec2::Zero());
  state_.viscous_force.assign(columns, Vec2::Zero());
  state_.artificial_force.assign(columns, Vec2::Zero());
}

void CompliantBase::gather(const BaseForces& forces) {
  std::fill(state_.force.begin(), state_.force.end(), Vec2::Zero());
  std::fill(state_.viscous_force.begin(), state_.viscous_force.end(), Vec2::Zero());
  std::fill(state_.artificial_force.begin(), state_.artificial_force.end(), Vec2::Zero());
  for (std::size_t k = 0; k < column_of_.size(); ++k) {  // in particle order: deterministic
    const std::uint32_t c = column_of_[k];
    state_.force[c] += forces.stress[k] + forces.viscous[k] + forces.artificial[k];
    state_.viscous_force[c] += forces.viscous[k];
    state_.artificial_force[c] += forces.artificial[k];
  }
}

void CompliantBase::hold_reactions(double weight) {
  state_.reaction.resize(state_.force.size());
  double total = 0.0;
  for (std::size_t c = 0; c < state_.force.size(); ++c) {
    state_.reaction[c] = -state_.force[c];
    total += state_.reaction[c].y();
  }
  const double share = (weight - total) / static_cast<double>(state_.force.size());
  for (Vec2& r : state_.reaction) r.y() += share;
}

double CompliantBase::kick(Particles& p, double dt, Works& works) const {
  if (!moving()) return 0.0;
  std::vector<Vec2> before(impedance_.size()), after(impedance_.size());
  for (std::size_t k = 0; k < column_of_.size(); ++k) before[column_of_[k]] = p.velocity[p.soil + k];
  double dashpot_work = 0.0;
  for (std::size_t c = 0; c < impedance_.size(); ++c) {
    const Vec2 unbalanced = state_.force[c] + state_.reaction[c];  // N/m
    after[c] = unbalanced.cwiseQuotient(impedance_[c]);
    if (held_x_[c]) after[c].x() = 0.0;
    const Vec2 moved = 0.5 * (before[c] + after[c]) * dt;  // m, over the kick
    // The dashpot and the reaction balance the pair forces: their work is -F_c . v dt.
    dashpot_work -= state_.force[c].dot(moved);
    works[kViscousWork] += state_.viscous_force[c].dot(moved);
    works[kArtificialWork] += state_.artificial_force[c].dot(moved);
  }
  for (std::size_t k = 0; k < column_of_.size(); ++k) p.velocity[p.soil + k] = after[column_of_[k]];
  return dashpot_work;
}

}  // namespace slopesph
