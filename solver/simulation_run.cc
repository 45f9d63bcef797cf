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

// Soil particle closest to each monitor point at the start of shaking.
std::vector<std::size_t> monitor_particles(const Particles& p,
                                           const std::vector<Monitor>& monitors) {
  std::vector<std::size_t> chosen;
  for (const Monitor& m : monitors) {
    std::size_t best = 0;
    double best_d2 = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < p.soil; ++i) {
      const double d2 = (p.position[i] - m.position).squaredNorm();
      if (d2 < best_d2) best_d2 = d2, best = i;
    }
    chosen.push_back(best);
  }
  return chosen;
}

// Frame buffers hold real particles only (ghosts are internal).
struct FrameBuffers {
  std::vector<Vec2> position, velocity, displacement;
  std::vector<Stress> stress;
  std::vector<double> plastic_strain;
  std::vector<std::uint8_t> failed;

  FrameView capture(const Particles& p, double time) {
    const auto n = static_cast<long>(p.real);
    position.assign(p.position.begin(), p.position.begin() + n);
    velocity.assign(p.velocity.begin(), p.velocity.begin() + n);
    displacement.assign(p.displacement.begin(), p.displacement.begin() + n);
    stress.assign(p.stress.begin(), p.stress.begin() + n);
    plastic_strain.assign(p.plastic_strain.begin(), p.plastic_strain.begin() + n);
    failed.assign(p.failed.begin(), p.failed.begin() + n);
    return {time, &position, &velocity, &displacement, &stress, &plastic_strain, &failed};
  }
};

}  // namespace

Energies SimulationImpl::energies() const {
  Energies e;
  for (std::size_t i = 0; i < p_.soil; ++i) {
    const double volume = p_.mass[i] / p_.density[i];
    e.kinetic += 0.5 * p_.mass[i] * p_.velocity[i].squaredNorm();
    e.strain += volume * strain_energy_density(elastic_, p_.stress[i]);
    e.plastic += plastic_work_[i];
  }
  e.gravity_work = works_[kGravityWork];
  e.base_work = works_[kBaseWork];
  e.viscosity = -works_[kViscousWork];
  e.rayleigh = -works_[kDampingWork];  // shaking: the only damping after the reset
  e.artificial_stress_work = works_[kArtificialWork];
  e.boundary_work = boundary_work_;
  return e;
}

void SimulationImpl::reset_after_gravity() {
  for (std::size_t i = 0; i < p_.soil; ++i) {
    p_.displacement[i].setZero();
    p_.velocity[i].setZero();
    p_.plastic_strain[i] = 0.0;
    // failed stays: a particle that reached its peak strength during loading keeps the residual.
    plastic_work_[i] = 0.0;
  }
  works_ = Works{};
  boundary_work_ = 0.0;
}

// Gravity loading (seed eqs. 18-19): ramped gravity, velocity damping (xi / dt) v, no Rayleigh
// damping, the base's stress extrapolated (geostatic).
GravityEquilibrium SimulationImpl::load_gravity(Observer& observer, const CancelToken& cancel,
                                                Progress& progress) {
  const GravityLoading& loading = scenario_.gravity_loading;
  progress.stage = Stage::gravity;
  progress.stage_duration = loading.duration;
  observer.on_progress(progress);
  double t = 0.0;
  evaluate(stable_step(false),
           {Vec2(0.0, -ramped_gravity(loading, 0.0)), loading.damping_ratio, false});
  while (t < loading.duration) {
    if (cancel.cancelled()) throw Cancelled();
    const double dt = std::min(stable_step(false), loading.duration - t);
    step(dt, {Vec2(0.0, -ramped_gravity(loading, t + dt)), loading.damping_ratio, false});
    t += dt;
    if (steps_ % kProgressEverySteps == 0) {
      progress.time = progress.stage_time = t;
      progress.step = steps_;
      progress.time_step = dt;
      observer.on_progress(progress);
    }
  }
  GravityEquilibrium equilibrium;
  equilibrium.kinetic_energy = energies().kinetic;
  const double gravity_work = works_[kGravityWork];
  equilibrium.kinetic_energy_ratio =
      gravity_work > 0.0 ? equilibrium.kinetic_energy / gravity_work : 0.0;
  equilibrium.max_velocity = max_speed_;
  equilibrium.steps = steps_;
  equilibrium.damping_dissipated = -works_[kDampingWork];
  return equilibrium;
}

// Shaking: body force -a_g(t) in the frame of the base, Rayleigh damping on, the base's stress
// advanced from its own strain rate. Returns the shaking time simulated.
double SimulationImpl::shake(Observer& observer, const CancelToken& cancel, Progress& progress,
                             long gravity_steps, BalanceTracker& balance) {
  const double shaking = shaking_duration(scenario_.ground_motion);
  progress.stage = Stage::shaking;
  progress.stage_duration = shaking;
  const std::vector<std::size_t> monitors = monitor_particles(p_, scenario_.output.monitors);
  FrameBuffers buffers;
  double next_frame = 0.0, next_sample = 0.0, ts = 0.0;
  const double g = scenario_.gravity_loading.gravity;
  auto observe = [&](double time) {
    const double a_g = base_acceleration(scenario_.ground_motion, time);
    if (time >= next_sample - 1e-12) {
      Sample sample;
      sample.time = time;
      sample.input_acceleration = a_g;
      sample.energies = energies();
      balance.add(sample.energies);
      for (std::size_t m : monitors)
        sample.monitors.push_back(
            {p_.displacement[m], p_.velocity[m], p_.acceleration[m] + Vec2(a_g, 0.0)});
      observer.on_sample(sample);
      next_sample += scenario_.output.sample_interval;
    }
    if (time >= next_frame - 1e-12) {
      observer.on_frame(buffers.capture(p_, time));
      next_frame += scenario_.output.frame_interval;
    }
  };
  auto forcing = [&](double time) {
    return Forcing{Vec2(-base_acceleration(scenario_.ground_motion, time), -g), 0.0, true, true};
  };
  evaluate(stable_step(true), forcing(0.0));
  observe(0.0);
  while (ts < shaking) {
    if (cancel.cancelled()) throw Cancelled();
    const long shaking_steps = steps_ - gravity_steps;  // done so far
    if (shaking_steps > 0 && shaking_steps % kFrequencyEverySteps == 0)
      measure_highest_frequency(kFrequencyIterations);
    const double dt = std::min(stable_step(true), shaking - ts);
    step(dt, forcing(ts + dt));
    ts += dt;
    observe(ts);
    if (steps_ % kProgressEverySteps == 0 || ts >= shaking) {
      progress.time = scenario_.gravity_loading.duration + ts;
      progress.stage_time = ts;
      progress.step = steps_;
      progress.time_step = dt;
      observer.on_progress(progress);
    }
  }
  if (next_frame - scenario_.output.frame_interval < ts - 1e-9)
    observer.on_frame(buffers.capture(p_, ts));
  return ts;
}

Summary SimulationImpl::run(Observer& observer, const CancelToken& cancel) {
  Progress progress;
  progress.total_time =
      scenario_.gravity_loading.duration + shaking_duration(scenario_.ground_motion);
  observer.on_start(particle_table(p_, scenario_));
  const GravityEquilibrium equilibrium = load_gravity(observer, cancel, progress);
  reset_after_gravity();
  measure_highest_frequency(kFirstFrequencyIterations);
  const std::vector<Vec2> shaking_start(p_.position.begin(),
                                        p_.position.begin() + static_cast<long>(p_.soil));
  const Energies at_start = energies();
  BalanceTracker balance(at_start);
  const double shaken = shake(observer, cancel, progress, equilibrium.steps, balance);
  const Energies at_end = energies();
  balance.add(at_end);

  Summary summary = summarize(p_, scenario_, shaking_start, kernel_.h());
  summary.gravity = equilibrium;
  summary.steps = steps_;
  summary.simulated_time = shaken;
  summary.csph_fallbacks = csph_fallbacks_;
  summary.highest_frequency = highest_frequency_;
  summary.energy = energy_budget(at_start, at_end, equilibrium.damping_dissipated);
  summary.energy.balance_error = balance.error();
  summary.warnings = trust_warnings(summary, scenario_, p_.soil);
  return summary;
}

Simulation::Simulation(const Scenario& scenario, const RunOptions& options)
    : impl_(std::make_unique<SimulationImpl>(scenario, options)) {}
Simulation::~Simulation() = default;
Summary Simulation::run(Observer& observer, const CancelToken& cancel) {
  return impl_->run(observer, cancel);
}
long Simulation::particle_count() const { return static_cast<long>(impl_->particles().real); }

}  // namespace slopesph
