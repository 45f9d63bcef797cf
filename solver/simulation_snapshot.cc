// A running simulation's snapshot and its restoration (solver/snapshot.h): plain copies of the
// state that the next steps read.
#include <stdexcept>

#include "solver/simulation_impl.h"

namespace slopesph {

RunSnapshot SimulationImpl::snapshot() const {
  RunSnapshot s;
  s.run = run_;
  SolverState& v = s.solver;
  v.particles = p_;
  v.neighbours = list_;
  v.listed_position = listed_position_;
  v.plastic_work = plastic_work_;
  v.pore_work = pore_work_;
  v.parts = parts_;
  v.works = works_;
  v.boundary_work = boundary_work_;
  v.compliant_base = compliant_.state();
  v.dashpot_work = dashpot_work_;
  v.steps = steps_;
  v.csph_fallbacks = csph_fallbacks_;
  v.rebuilds = rebuilds_;
  v.max_speed = max_speed_;
  v.accelerations_finite = accelerations_finite_;
  v.time = time_;
  v.highest_frequency = highest_frequency_;
  v.frequency_mode = frequency_mode_;
  v.damping_frequency = damping_frequency_;
  v.damping_mode = damping_mode_;
  v.free_field = free_field_.state();
  return s;
}

void SimulationImpl::restore(const RunSnapshot& s) {
  const SolverState& v = s.solver;
  // The constructor built this scenario's particles: a snapshot of another has other counts.
  const Particles& q = v.particles;
  const bool same_particles = q.soil == p_.soil && q.real == p_.real &&
                              v.plastic_work.size() == p_.soil &&
                              v.pore_work.size() == p_.soil &&
                              v.parts.artificial.size() == p_.soil &&
                              (v.parts.stiffness_power.empty() ||
                               v.parts.stiffness_power.size() == p_.soil) &&
                              v.listed_position.size() == p_.real &&
                              q.velocity.size() == q.size() && q.stress.size() == q.size();
  if (!same_particles) throw std::invalid_argument("the snapshot is not of this scenario's particles");
  const std::size_t columns = compliant_.impedance().size();
  const CompliantBaseState& c = v.compliant_base;
  const bool same_base = c.force.size() == columns && c.viscous_force.size() == columns &&
                         c.artificial_force.size() == columns &&
                         (c.reaction.empty() || c.reaction.size() == columns);
  if (!same_base) throw std::invalid_argument("the snapshot is not of this scenario's base");
  if (s.run.stage != Stage::gravity && s.run.stage != Stage::shaking)
    throw std::invalid_argument("the snapshot is not of a running stage");
  run_ = s.run;
  p_ = q;
  list_ = v.neighbours;
  listed_position_ = v.listed_position;
  plastic_work_ = v.plastic_work;
  pore_work_ = v.pore_work;
  parts_ = v.parts;
  works_ = v.works;
  boundary_work_ = v.boundary_work;
  compliant_.state() = c;
  dashpot_work_ = v.dashpot_work;
  steps_ = v.steps;
  csph_fallbacks_ = v.csph_fallbacks;
  rebuilds_ = v.rebuilds;
  max_speed_ = v.max_speed;
  accelerations_finite_ = v.accelerations_finite;
  time_ = v.time;
  highest_frequency_ = v.highest_frequency;
  frequency_mode_ = v.frequency_mode;
  damping_frequency_ = v.damping_frequency;
  damping_mode_ = v.damping_mode;
  free_field_.restore(scenario_, domain_, p_, list_, v.free_field);
  resumed_ = true;
}

}  // namespace slopesph
