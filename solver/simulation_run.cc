// The stages of a run: gravity loading (seed eqs. 18-19, quarter-sine ramp, validation.md
// section 8), the reset that keeps stresses only, and base shaking with Rayleigh damping.
#include <algorithm>
#include <cmath>

#include "solver/ground_motion.h"
#include "solver/kinematics.h"
#include "solver/simulation_impl.h"
#include "solver/summary_builder.h"
#include "solver/trust.h"

namespace slopesph {

namespace {

constexpr long kProgressEverySteps = 20;
// The damped step limit follows the highest frequency of the elastic operator on the particles
// (highest_frequency.h): measured from a random start when the shaking starts, then re-measured
// from the last mode as the slope deforms (about 1 % of the steps' cost).
constexpr int kFirstFrequencyIterations = 300;
constexpr int kFrequencyIterations = 40;
constexpr long kFrequencyEverySteps = 2000;

// Soil particle closest to each monitor point at the start of shaking (`start`: soil positions).
std::vector<std::size_t> monitor_particles(const std::vector<Vec2>& start,
                                           const std::vector<Monitor>& monitors) {
  std::vector<std::size_t> chosen;
  for (const Monitor& m : monitors) {
    std::size_t best = 0;
    double best_d2 = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < start.size(); ++i) {
      const double d2 = (start[i] - m.position).squaredNorm();
      if (d2 < best_d2) best_d2 = d2, best = i;
    }
    chosen.push_back(best);
  }
  return chosen;
}

}  // namespace

// Frame buffers hold real particles only (ghosts are internal).
struct FrameBuffers {
  std::vector<Vec2> position, velocity, displacement;
  std::vector<Stress> stress;
  std::vector<double> plastic_strain, pore_pressure;
  std::vector<std::uint8_t> failed;

  FrameView capture(const Particles& p, double time) {
    const auto n = static_cast<long>(p.real);
    position.assign(p.position.begin(), p.position.begin() + n);
    velocity.assign(p.velocity.begin(), p.velocity.begin() + n);
    displacement.assign(p.displacement.begin(), p.displacement.begin() + n);
    stress.assign(p.stress.begin(), p.stress.begin() + n);
    plastic_strain.assign(p.plastic_strain.begin(), p.plastic_strain.begin() + n);
    failed.assign(p.failed.begin(), p.failed.begin() + n);
    pore_pressure.assign(p.pore_pressure.begin(), p.pore_pressure.begin() + n);
    return {time,    &position,       &velocity, &displacement, &stress, &plastic_strain,
            &failed, &pore_pressure};
  }
};

Energies SimulationImpl::energies() const {
  Energies e;
  for (std::size_t i = 0; i < p_.soil; ++i) {
    const double volume = p_.mass[i] / p_.density[i];
    e.kinetic += 0.5 * p_.mass[i] * p_.velocity[i].squaredNorm();
    e.strain += volume * strain_energy_density(soils_[p_.material[i]].elastic, p_.stress[i]);
    e.plastic += plastic_work_[i];
    e.pore_pressure_work += pore_work_[i];
  }
  e.gravity_work = works_[kGravityWork];
  e.base_work = works_[kBaseWork];
  e.viscosity = -works_[kViscousWork];
  e.rayleigh = -works_[kDampingWork];  // shaking: the only damping after the reset
  e.artificial_stress_work = works_[kArtificialWork];
  e.boundary_work = boundary_work_;
  e.side_dashpot_work = works_[kSideDashpotWork];
  e.side_stress_work = works_[kSideStressWork];
  e.base_dashpot_work = dashpot_work_;
  return e;
}

void SimulationImpl::reset_after_gravity() {
  for (std::size_t i = 0; i < p_.soil; ++i) {
    p_.displacement[i].setZero();
    p_.velocity[i].setZero();
    p_.plastic_strain[i] = 0.0;
    // failed stays: a particle that reached its peak strength during loading keeps the residual.
    plastic_work_[i] = 0.0;
    pore_work_[i] = 0.0;
  }
  works_ = Works{};
  boundary_work_ = 0.0;
  dashpot_work_ = 0.0;
}

void SimulationImpl::pause_point(Observer& observer, const CancelToken& cancel) {
  const bool stopping = cancel.cancelled();
  if (observer.snapshot_due(stopping)) observer.on_snapshot(snapshot());
  if (stopping) throw Cancelled();
}

Forcing gravity_forcing(const GravityLoading& loading, double t, double dt) {
  const double g = ramped_gravity(loading, t + dt);
  return {Vec2(0.0, -g), loading.damping_ratio, false, false, kGravityBaseRelaxation,
          g - ramped_gravity(loading, t)};
}

// Gravity loading (seed eqs. 18-19): ramped gravity, velocity damping (xi / dt) v, no Rayleigh
// damping, the base's stress relaxing toward the extrapolated geostatic one (relax_base_stress).
void SimulationImpl::load_gravity(Observer& observer, const CancelToken& cancel,
                                  Progress& progress, bool starting) {
  const GravityLoading& loading = scenario_.gravity_loading;
  double& t = run_.stage_time;
  progress.stage = Stage::gravity;
  progress.stage_duration = loading.duration;
  progress.time = progress.stage_time = t;
  progress.step = steps_;
  observer.on_progress(progress);
  if (starting) {
    evaluate(stable_step(false),
             gravity_forcing(loading, 0.0, 0.0));
  }
  while (t < loading.duration) {
    pause_point(observer, cancel);
    const double dt = std::min(stable_step(false), loading.duration - t);
    step(dt, gravity_forcing(loading, t, dt));
    t += dt;
    if (steps_ % kProgressEverySteps == 0) {
      progress.time = progress.stage_time = t;
      progress.step = steps_;
      progress.time_step = dt;
      observer.on_progress(progress);
    }
  }
}

// The end of gravity loading as the summary reports it, the reset that keeps stresses only, the
// first measurement of the highest frequency, and the records the shaking starts from.
void SimulationImpl::begin_shaking() {
  GravityEquilibrium& equilibrium = run_.equilibrium;
  equilibrium.kinetic_energy = energies().kinetic;
  const double gravity_work = works_[kGravityWork];
  equilibrium.kinetic_energy_ratio =
      gravity_work > 0.0 ? equilibrium.kinetic_energy / gravity_work : 0.0;
  equilibrium.max_velocity = max_speed_;
  equilibrium.yielded_particles = static_cast<long>(
      std::count_if(p_.failed.begin(), p_.failed.begin() + static_cast<long>(p_.soil),
                    [](std::uint8_t failed) { return failed != 0; }));
  equilibrium.steps = steps_;
  equilibrium.damping_dissipated = -works_[kDampingWork];
  reset_after_gravity();
  start_free_field();
  measure_highest_frequency(kFirstFrequencyIterations);
  run_.shaking_start.assign(p_.position.begin(), p_.position.begin() + static_cast<long>(p_.soil));
  run_.balance = BalanceTracker(energies()).state();
  run_.stage = Stage::shaking;
  run_.stage_time = run_.next_sample = run_.next_frame = 0.0;
}

void SimulationImpl::observe_shaking(Observer& observer, double time,
                                     const std::vector<std::size_t>& monitors,
                                     FrameBuffers& buffers) {
  const double a_g = base_acceleration(scenario_.ground_motion, time);
  if (time >= run_.next_sample - 1e-12) {
    Sample sample;
    sample.time = time;
    sample.input_acceleration = a_g;
    sample.energies = energies();
    BalanceTracker balance(run_.balance);
    balance.add(sample.energies);
    run_.balance = balance.state();
    for (std::size_t m : monitors)
      sample.monitors.push_back(
          {p_.displacement[m], p_.velocity[m], p_.acceleration[m] + Vec2(a_g, 0.0)});
    observer.on_sample(sample);
    run_.next_sample += scenario_.output.sample_interval;
  }
  if (time >= run_.next_frame - 1e-12) {
    observer.on_frame(buffers.capture(p_, time));
    run_.next_frame += scenario_.output.frame_interval;
  }
}

// Shaking: body force -a_g(t) in the frame of the base (of the outcrop motion on a compliant base,
// compliant_base.h), Rayleigh damping on, the base's stress advanced from its own strain rate.
void SimulationImpl::shake(Observer& observer, const CancelToken& cancel, Progress& progress,
                           bool starting) {
  const double shaking = shaking_duration(scenario_.ground_motion);
  double& ts = run_.stage_time;
  progress.stage = Stage::shaking;
  progress.stage_duration = shaking;
  progress.time = scenario_.gravity_loading.duration + ts;
  progress.stage_time = ts;
  progress.step = steps_;
  observer.on_progress(progress);
  const std::vector<std::size_t> monitors =
      monitor_particles(run_.shaking_start, scenario_.output.monitors);
  FrameBuffers buffers;
  const double g = scenario_.gravity_loading.gravity;
  auto forcing = [&](double time) {
    return Forcing{Vec2(-base_acceleration(scenario_.ground_motion, time), -g), 0.0, true, true,
                   0.0, 0.0, compliant_.active()};
  };
  if (starting) {
    evaluate(stable_step(true), forcing(0.0));
    // The geostatic forces on a compliant base's columns become its static reactions.
    if (compliant_.active()) {
      double weight = 0.0;  // N/m
      for (std::size_t i = 0; i < p_.soil; ++i) weight += p_.mass[i] * g;
      compliant_.hold_reactions(weight);
    }
    observe_shaking(observer, 0.0, monitors, buffers);
  }
  while (ts < shaking) {
    pause_point(observer, cancel);
    const long shaking_steps = steps_ - run_.equilibrium.steps;  // done so far
    if (shaking_steps > 0 && shaking_steps % kFrequencyEverySteps == 0)
      measure_highest_frequency(kFrequencyIterations);
    const double dt = std::min(stable_step(true), shaking - ts);
    step(dt, forcing(ts + dt));
    ts += dt;
    observe_shaking(observer, ts, monitors, buffers);
    if (steps_ % kProgressEverySteps == 0 || ts >= shaking) {
      progress.time = scenario_.gravity_loading.duration + ts;
      progress.stage_time = ts;
      progress.step = steps_;
      progress.time_step = dt;
      observer.on_progress(progress);
    }
  }
  if (run_.next_frame - scenario_.output.frame_interval < ts - 1e-9)
    observer.on_frame(buffers.capture(p_, ts));
}

Summary SimulationImpl::finish_summary() {
  const Energies at_end = energies();
  BalanceTracker balance(run_.balance);
  balance.add(at_end);
  Summary summary = summarize(p_, scenario_, run_.shaking_start, kernel_.h());
  summary.gravity = run_.equilibrium;
  summary.steps = steps_;
  summary.simulated_time = run_.stage_time;
  summary.csph_fallbacks = csph_fallbacks_;
  summary.highest_frequency = highest_frequency_;
  for (int side = 0; side < 2; ++side)
    summary.free_field_failure[side] = free_field_.side(side).column.yielded_range();
  summary.energy =
      energy_budget(run_.balance.start, at_end, run_.equilibrium.damping_dissipated);
  summary.energy.balance_error = balance.error();
  summary.warnings = trust_warnings(summary, scenario_, p_.soil);
  return summary;
}

Summary SimulationImpl::run(Observer& observer, const CancelToken& cancel) {
  Progress progress;
  progress.total_time =
      scenario_.gravity_loading.duration + shaking_duration(scenario_.ground_motion);
  bool starting = !resumed_;
  if (starting) observer.on_start(particle_table(p_, scenario_));
  if (run_.stage == Stage::gravity) {
    load_gravity(observer, cancel, progress, starting);
    begin_shaking();
    starting = true;
  }
  shake(observer, cancel, progress, starting);
  return finish_summary();
}

Simulation::Simulation(const Scenario& scenario, const RunOptions& options)
    : impl_(std::make_unique<SimulationImpl>(scenario, options)) {}
Simulation::Simulation(const Scenario& scenario, const RunOptions& options,
                       const RunSnapshot& snapshot)
    : Simulation(scenario, options) {
  impl_->restore(snapshot);
}
Simulation::~Simulation() = default;
Summary Simulation::run(Observer& observer, const CancelToken& cancel) {
  return impl_->run(observer, cancel);
}
long Simulation::particle_count() const { return static_cast<long>(impl_->particles().real); }

}  // namespace slopesph
