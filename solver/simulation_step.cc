// One time step of the SPH solver. Sources: leapfrog (seed eqs. 15-16), CSPH velocity gradient
// (seed eq. 5), Jaumann stress rate + Mohr-Coulomb (seed eq. 17), continuity, momentum with
// artificial viscosity (seed eqs. 7, 12-14), Rayleigh damping for SPH (seed eqs. 8-11, read as
// alpha_R v_rel + div(beta_i d(sigma)/dt) / rho, damping.h), gravity-loading damping (seed eq. 19).
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "solver/csph.h"
#include "solver/damping.h"
#include "solver/domain_guard.h"
#include "solver/geometry.h"
#include "solver/highest_frequency.h"
#include "solver/kick_drift.h"
#include "solver/pore_pressure.h"
#include "solver/simulation_impl.h"
#include "solver/stress_update.h"

namespace slopesph {

SimulationImpl::SimulationImpl(const Scenario& scenario, const RunOptions& options)
    : scenario_(scenario),
      domain_(model_domain(scenario)),
      threads_(std::max(1, options.threads)),
      kernel_(scenario.discretization.particle_spacing *
              scenario.discretization.smoothing_length_ratio),
      soils_(soil_models(scenario)),
      walls_(domain_.walls),
      skin_(0.2 * kernel_.h()),
      p_(build_particles(scenario)),
      scratch_(make_pair_scratch()),
      compliant_(scenario, p_) {
  if (compliant_.active() && scenario.ground_motion.motion_at == GroundMotion::RecordedAt::within)
    throw std::invalid_argument(
        "a compliant base needs an outcrop motion: a within motion would need deconvolution");
  momentum_ = momentum_parameters(scenario);
  overburden_ = overburden_per_gravity(p_, scenario.discretization.particle_spacing, soils_,
                                       scenario.water_table);
  plastic_work_.assign(p_.soil, 0.0);
  pore_work_.assign(p_.soil, 0.0);
  for (auto* part : {&parts_.artificial, &parts_.viscous, &parts_.damping})
    part->assign(p_.soil, Vec2::Zero());
  listed_position_.clear();
  refresh_neighbours(std::numeric_limits<double>::infinity());
}

double SimulationImpl::stable_step(bool rayleigh_active) const {
  // 0 until measured: stable_time_step then takes the lattice bound.
  double omega = highest_frequency_, damping = damping_frequency_;
  if (free_field_.active()) {  // the free-field columns are part of the step too
    const double bound = max_lattice_frequency(scenario_);
    const double column = free_field_.highest_frequency();
    omega = std::max(omega > 0.0 ? omega : bound, column);
    damping = std::max(damping > 0.0 ? damping : bound, column);
  }
  return stable_time_step(scenario_, max_speed_, rayleigh_active, omega, damping);
}

void SimulationImpl::start_free_field() {
  if (scenario_.discretization.side_boundary == SideBoundary::roller) {
    free_field_.watch(scenario_, domain_, p_);  // where level ground would fail, for the summary
    return;
  }
  if (scenario_.discretization.side_boundary != SideBoundary::free_field) return;
  free_field_.start(scenario_, domain_, p_);
  p_.free_field_ghosts = true;
  refresh_ghosts();
  free_field_.on_rebuild(p_, list_);
}

void SimulationImpl::refresh_ghosts() {
  update_ghosts(p_);
  if (free_field_.active()) free_field_.write_ghosts(p_);
}

namespace {

// The iteration approaches w from below: a lower value counts only once converged.
void keep_estimate(FrequencyEstimate e, double& omega, std::vector<Vec2>& mode) {
  if (!(e.omega > 0.0)) return;  // no stiffness (no soil): keep what there was
  const bool converged = e.residual < kFrequencyConverged;
  if (converged || e.omega > omega) omega = e.omega;
  mode = std::move(e.mode);
}

}  // namespace

void SimulationImpl::measure_highest_frequency(int iterations) {
  if (!(scenario_.damping.beta > 0.0)) return;  // only the stiffness damping's limit needs it
  keep_estimate(highest_elastic_frequency(scenario_, p_, list_, cache_, frequency_mode_,
                                          iterations, threads_),
                highest_frequency_, frequency_mode_);
  keep_estimate(highest_elastic_frequency(scenario_, p_, list_, cache_, damping_mode_, iterations,
                                          threads_, FrequencyOperator::damping),
                damping_frequency_, damping_mode_);
}

// One pass over the soil for the leapfrog's kick and drift (seed eqs. 15-16): v += a dt with the
// side columns held, then x += v dt, and the checks that read the new state: the largest speed,
// how far a particle has moved since the last neighbour rebuild, and the first soil particle
// outside the domain (domain_guard.h); in a periodic model soil crossing a seam re-enters at the
// other (domain.h). One parallel region instead of three: on 2 cores with passive OpenMP waiting
// each region costs ~15 us of sleeping and waking, 4 % of a 0.5 m step. Adds each force's work
// over the kick to works_ (energy_account.h). The largest square speed is taken and its root
// once: sqrt is monotonic, so the result is the same. Per particle the arithmetic is that of a
// kick followed by a drift (kick_drift.h), so the state does not depend on the fusion.
SimulationImpl::Advance SimulationImpl::kick_and_drift(double dt) {
  double fastest2 = 0.0, moved2 = 0.0;
  bool nan = false;
  const bool listed = listed_position_.size() == p_.real;
  const std::size_t chunks = (p_.soil + kWorkChunk - 1) / kWorkChunk;
  work_chunks_.resize(chunks);  // every chunk's sums are written whole
  const auto chunk_count = static_cast<long>(chunks);
  if (free_field_.active()) {
    // Before the velocities change: the kick's mean velocity is v + a dt / 2.
    free_field_.add_kick_work(p_, dt, works_[kSideDashpotWork], works_[kSideStressWork]);
    free_field_.kick(dt);
    free_field_.drift(dt);  // the columns' own state only: the soil's domain moves with them
  }
  const ModelDomain domain = free_field_.active() ? free_field_.moving_domain(domain_) : domain_;
  const KickDriftArrays arrays{
      .velocity = p_.velocity.data(),
      .acceleration = p_.acceleration.data(),
      .position = p_.position.data(),
      .displacement = p_.displacement.data(),
      .internal = p_.internal_acceleration.data(),
      .artificial = parts_.artificial.data(),
      .viscous = parts_.viscous.data(),
      .damping = parts_.damping.data(),
      .listed = listed ? listed_position_.data() : nullptr,
      .mass = p_.mass.data(),
      .side_fixed = p_.side_fixed.data(),
      .stiffness_power =
          parts_.stiffness_power.empty() ? nullptr : parts_.stiffness_power.data()};
  const long soil = static_cast<long>(p_.soil);
  long outside = soil;  // the lowest index outside: the same in any order, for any thread count
#pragma omp parallel for num_threads(threads_) schedule(static) \
    reduction(max : fastest2, moved2) reduction(| : nan) reduction(min : outside)
  for (long c = 0; c < chunk_count; ++c) {
    const auto first = static_cast<std::size_t>(c) * kWorkChunk;
    const KickDriftChunk run = kick_and_drift_run(
        arrays, first, std::min(first + kWorkChunk, p_.soil), dt, parts_.body, domain);
    work_chunks_[static_cast<std::size_t>(c)] = run.works;
    fastest2 = std::max(fastest2, run.fastest2);
    moved2 = std::max(moved2, run.moved2);
    nan |= run.nan;
    if (run.outside >= 0) outside = std::min(outside, run.outside);
  }
  const Works kicked = sum_chunks(work_chunks_);
  for (std::size_t k = 0; k < kWorkTerms; ++k) works_[k] += kicked[k];
  // The base's term of the damping stress's work (kick_drift.h).
  works_[kStressWork] += parts_.base_stiffness_power * dt;
  works_[kDampingWork] -= parts_.base_stiffness_power * dt;
  if (free_field_.active()) free_field_.keep_base_velocities(p_);
  dashpot_work_ += compliant_.kick(p_, dt, works_);
  if (free_field_.active()) free_field_.add_base_kick_work(p_, dt, works_[kSideStressWork]);
  // A rigid base does not move relative to its own frame; a compliant one moves with its columns.
  if (compliant_.moving()) {
    for (std::size_t b = p_.soil; b < p_.real; ++b) {
      p_.position[b] += p_.velocity[b] * dt;
      p_.displacement[b] += p_.velocity[b] * dt;
      if (listed) moved2 = std::max(moved2, (p_.position[b] - listed_position_[b]).squaredNorm());
    }
  }
  Advance a;
  a.max_speed = nan ? std::numeric_limits<double>::quiet_NaN() : std::sqrt(fastest2);
  if (!listed) {
    a.moved2 = std::numeric_limits<double>::infinity();
  } else if (free_field_.active()) {
    // A free-field ghost moves with the free field too (free_field.h): its drift counts.
    const double moved = std::sqrt(moved2) + free_field_.ghost_drift();
    a.moved2 = moved * moved;
  } else {
    a.moved2 = moved2;
  }
  a.outside = exit_of(p_, outside, domain);
  a.domain = domain;
  return a;
}

// Verlet list: rebuilt only when some particle moved more than half the skin since the last build.
void SimulationImpl::refresh_neighbours(double moved2) {
  if (moved2 < 0.25 * skin_ * skin_) {
    refresh_ghosts();
    return;
  }
  const double radius = kernel_.support_radius() + skin_;
  make_ghosts(p_, walls_, radius);
  if (free_field_.active()) free_field_.write_ghosts(p_);
  // Half lists for soil (pair loops visit each pair once), full for the base (its stress).
  list_ = find_neighbours(p_.position, p_.real, radius, threads_, p_.soil);
  listed_position_.assign(p_.position.begin(), p_.position.begin() + static_cast<long>(p_.real));
  if (free_field_.active()) free_field_.on_rebuild(p_, list_);
  ++rebuilds_;
}

// The pair cache for the new positions, the velocity gradient (CSPH) and, in the same parallel
// region, each particle's stress update: continuity, Jaumann rotation, Hooke increment,
// Mohr-Coulomb return, artificial stress. The barrier after the gradient states are packed
// completes the cache before the pair loop reads it.
void SimulationImpl::update_stress(double dt) {
  prepare_pair_cache(p_, list_, cache_, threads_);
  prepare_gradient_sums(p_, *scratch_, threads_);
  size_momentum_columns(p_, columns_);
  // The damping stress's power, for the next kick's budget (kick_drift.h); none without it.
  if (damping_stress_) parts_.stiffness_power.resize(p_.soil);
  else parts_.stiffness_power.clear();
  const DampingStress damping{scenario_.damping.beta, parts_.stiffness_power};
  const StressModel model{soils_, p_.material, scenario_.artificial_stress.coefficient};
  const bool water = has_water_table(scenario_);
  const std::size_t groups = (p_.soil + kStressGroup - 1) / kStressGroup;
  long fallbacks = 0;
  stress_balance_.adapt(threads_);
#pragma omp parallel num_threads(threads_)
  {
    fill_pair_cache(p_, list_, kernel_, cache_);
    accumulate_gradient_sums(p_, list_, cache_, *scratch_);
    // Plastic returns cost several times an elastic update and cluster in the slope: the split
    // follows the measured times, in whole groups (each particle's update is independent of the
    // split).
    const double start = omp_get_wtime();
    const auto [first_group, end_group] = stress_balance_.my_range(groups);
    const std::size_t begin = first_group * kStressGroup;
    const std::size_t end = std::min(end_group * kStressGroup, p_.soil);
    const long mine = update_stresses(p_, *scratch_, columns_, model, dt, begin, end,
                                      plastic_work_, water ? &pore_work_ : nullptr,
                                      damping_stress_ ? &damping : nullptr);
    stress_balance_.record(omp_get_wtime() - start);
#pragma omp atomic
    fallbacks += mine;
  }
  csph_fallbacks_ += fallbacks;
}

void SimulationImpl::apply_boundaries(double dt, const Forcing& f) {
  const bool damping = damping_stress_;  // set by step() for a Rayleigh step with beta > 0
  const std::size_t base = p_.real - p_.soil;
  parts_.base_stiffness_power = 0.0;
  if (f.elastic_base) {
    // The soil's work on the base's stress is minus the base's stress power (forces.h). The
    // base's damping stress: beta times its constitutive rate, Hooke's increment over dt without
    // the Jaumann rotation, as the soil's (damping.h), with its power.
    base_damping_.resize(damping ? base : 0);
    const BaseStressPower power =
        advance_base_stress(p_, list_, kernel_, soils_, dt, threads_,
                            damping ? scenario_.damping.beta / dt : 0.0,
                            damping ? &base_damping_ : nullptr);
    boundary_work_ -= power.stress * dt;
    parts_.base_stiffness_power = power.damping;
  } else {
    // A base that follows the soil (gravity loading, which has no Rayleigh damping; tests that
    // shake such a base) has no constitutive rate: beta times its stress change, no power.
    if (damping) base_before_.assign(p_.stress.begin() + static_cast<long>(p_.soil),
                                     p_.stress.begin() + static_cast<long>(p_.real));
    if (f.base_relaxation > 0.0) {
      relax_base_stress(p_, list_, kernel_, f.body, soils_, overburden_, f.gravity_increment, dt,
                        f.base_relaxation, base_target_, threads_);
    } else {
      assign_base_stress(p_, list_, kernel_, f.body, soils_, threads_);
    }
    if (damping) {
      base_damping_.resize(base);
      const double w = scenario_.damping.beta / dt;
      for (std::size_t k = 0; k < base; ++k)
        base_damping_[k] = w * (p_.stress[p_.soil + k] + (-1.0) * base_before_[k]);
    }
  }
  for (std::size_t b = p_.soil; b < p_.real; ++b)
    p_.artificial_stress[b] =
        artificial_stress(p_.stress[b], p_.density[b], scenario_.artificial_stress.coefficient);
  refresh_ghosts();
}

// The boundary stage, then the momentum sums and, in the same parallel region, each particle's
// acceleration with damping (seed eqs. 8-11 or 19, damping.h) and the side walls held.
void SimulationImpl::compute_forces(double dt, const Forcing& f) {
  if (free_field_.active()) free_field_.accelerate(f.body.x(), scenario_.damping, f.rayleigh, dt);
  apply_boundaries(dt, f);
  const RayleighDamping& rd = scenario_.damping;
  double max_speed2 = 0.0;  // the largest squared speed, as in kick()
  bool finite = true;
  const auto soil = static_cast<long>(p_.soil);
  parts_.body = f.body;
  prepare_momentum_sums(p_, *scratch_, threads_);
#pragma omp parallel num_threads(threads_)
  {
    // The base and the ghosts, after the boundary stage.
    pack_momentum_columns(p_, columns_, p_.soil, damping_stress_ ? &base_damping_ : nullptr);
    accumulate_momentum_sums(p_, list_, cache_, columns_, momentum_, *scratch_);
    // nowait: the region's end is the barrier that completes the loop and its reductions.
#pragma omp for schedule(static) nowait reduction(max : max_speed2) reduction(& : finite)
    for (long q = 0; q < soil; ++q) {
      const auto i = static_cast<std::size_t>(q);
      const MomentumAccelerations a =
          momentum_accelerations(*scratch_, i, p_.density[i], momentum_.artificial_stress);
      const Vec2& v = p_.velocity[i];
      Vec2 damping = loading_damping(f.loading_damping, dt, v);
      if (f.rayleigh) damping += rayleigh_mass_damping(rd, v);
      p_.internal_acceleration[i] = a.stress;
      parts_.artificial[i] = a.artificial;
      parts_.viscous[i] = a.viscous;
      parts_.damping[i] = damping;
      p_.acceleration[i] = a.stress + a.artificial + a.viscous + damping + f.body;
      hold_on_side_wall(p_, i);
      max_speed2 = std::max(max_speed2, v.squaredNorm());
      finite &= p_.acceleration[i].allFinite();
    }
  }
  max_speed_ = std::sqrt(max_speed2);
  accelerations_finite_ = finite;
  if (free_field_.active()) {
    free_field_.add_dashpots(p_);
    free_field_.measure_ghost_forces(p_, list_, kernel_);
  }
  if (f.compliant_base && compliant_.active()) {
    base_pair_forces(p_, list_, base_force_columns(damping_stress_), momentum_, base_forces_,
                     threads_);
    compliant_.gather(base_forces_);
  }
}

// The columns a compliant base's pair forces take: the stresses alone. The damping stress in the
// step's columns would close a loop through the massless base columns, whose velocity is their
// force over their impedance (compliant_base.h): beta D : L of that velocity back into the force,
// with a gain that a smaller step does not lower (measured: the 2 m free-field example on a
// compliant base blew up in the first shaking step). So the base is held by the stresses, as it
// was when the damping stress had columns of its own.
const MomentumColumns& SimulationImpl::base_force_columns(bool damping_stress) {
  if (!damping_stress) return columns_;
  size_momentum_columns(p_, stress_columns_);
#pragma omp parallel num_threads(threads_)
  pack_momentum_columns(p_, stress_columns_, 0);
  return stress_columns_;
}

void SimulationImpl::check_stability(long step, double time) const {
  const double limit = fastest_p_wave_speed(scenario_);
  const bool bad = !(max_speed_ <= limit) || !accelerations_finite_;  // also catches NaN
  if (!bad) return;
  long worst = -1;
  double worst_speed = -1.0;
  for (std::size_t i = 0; i < p_.soil; ++i) {
    const double speed = p_.velocity[i].norm();
    const bool finite = p_.acceleration[i].allFinite() && std::isfinite(speed);
    if (!finite || speed > worst_speed) {
      worst = static_cast<long>(i);
      worst_speed = finite ? speed : std::numeric_limits<double>::infinity();
      if (!finite) break;
    }
  }
  std::ostringstream message;
  message << "numerical instability at step " << step << ", t = " << time << " s, particle "
          << worst << " at (" << p_.position[static_cast<std::size_t>(worst)].x() << ", "
          << p_.position[static_cast<std::size_t>(worst)].y() << ") m: speed " << worst_speed
          << " m/s exceeds the P-wave speed " << limit << " m/s or is not finite";
  throw NumericalInstability(message.str(), step, time, worst);
}

void SimulationImpl::evaluate(double dt, const Forcing& forcing) {
  // No stress update precedes it, so no stress rate: no stiffness damping in this evaluation.
  damping_stress_ = false;
  parts_.stiffness_power.clear();
  compute_pair_cache(p_, list_, kernel_, cache_, threads_);
  assign_pore_pressures(p_, scenario_.water_table, -forcing.body.y(), threads_);
  // No stress update precedes the first evaluation: the soil's columns from its current state.
  size_momentum_columns(p_, columns_);
#pragma omp parallel num_threads(threads_)
  pack_momentum_columns(p_, columns_, 0);
  compute_forces(dt, forcing);
}

void SimulationImpl::step(double dt, const Forcing& forcing) {
  // A runaway acceleration shows in the kicked speeds: stop after one drift, before any particle
  // moves far (at most one step at the P-wave speed, a tenth of h).
  const Advance moved = kick_and_drift(dt);
  max_speed_ = moved.max_speed;
  check_stability(steps_ + 1, time_ + dt);
  throw_if_outside(moved.outside, moved.domain, steps_ + 1, time_ + dt);
  refresh_neighbours(moved.moved2);
  // The pore pressure at the new positions, under the gravity of the step's end (body = (., -g)).
  assign_pore_pressures(p_, scenario_.water_table, -forcing.body.y(), threads_);
  if (free_field_.active()) free_field_.keep_stress_before(p_);
  damping_stress_ = forcing.rayleigh && scenario_.damping.beta > 0.0;
  update_stress(dt);
  compute_forces(dt, forcing);
  if (free_field_.watching())
    free_field_.advance_watched(scenario_, dt, forcing.body.x(), forcing.rayleigh);
  if (free_field_.active())
    works_[kSideStressWork] += free_field_.strain_work(p_, list_, kernel_, dt);
  time_ += dt;
  ++steps_;
  check_stability(steps_, time_);
}

}  // namespace slopesph
