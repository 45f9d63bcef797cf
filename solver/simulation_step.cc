// One time step of the SPH solver. Sources: leapfrog (seed eqs. 15-16), CSPH velocity gradient
// (seed eq. 5), Jaumann stress rate + Mohr-Coulomb (seed eq. 17), continuity, momentum with
// artificial viscosity (seed eqs. 7, 12-14), Rayleigh damping for SPH (seed eqs. 8-11, read as
// alpha_R v_rel + beta_R d(f_int)/dt), gravity-loading damping (seed eq. 19).
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "solver/csph.h"
#include "solver/damping.h"
#include "solver/geometry.h"
#include "solver/kinematics.h"
#include "solver/simulation_impl.h"

namespace slopesph {

namespace {

MohrCoulomb make_material(const Material& m) {
  return MohrCoulomb(elastic_constants(m), {m.cohesion_peak, m.friction_angle_peak},
                     {m.cohesion_residual, m.friction_angle_residual}, m.dilation_angle);
}

SideWalls side_walls(const Scenario& s) {
  const BoundingBox box = bounding_box(soil_polygon(s.geometry));
  return {box.min.x(), box.max.x()};
}

}  // namespace

SimulationImpl::SimulationImpl(const Scenario& scenario, const RunOptions& options)
    : scenario_(scenario),
      threads_(std::max(1, options.threads)),
      elastic_(elastic_constants(scenario.material)),
      kernel_(scenario.discretization.particle_spacing *
              scenario.discretization.smoothing_length_ratio),
      material_(make_material(scenario.material)),
      walls_(side_walls(scenario)),
      skin_(0.2 * kernel_.h()),
      p_(build_particles(scenario)) {
  momentum_ = momentum_parameters(scenario);
  plastic_work_.assign(p_.soil, 0.0);
  damping_work_.assign(p_.soil, 0.0);
  listed_position_.clear();
  refresh_neighbours();
}

double SimulationImpl::stable_step(bool rayleigh_active) const {
  return stable_time_step(scenario_, max_speed_, rayleigh_active);
}

void SimulationImpl::kick(double dt) {
  const auto soil = static_cast<long>(p_.soil);
#pragma omp parallel for num_threads(threads_) schedule(static)
  for (long q = 0; q < soil; ++q) {
    const auto i = static_cast<std::size_t>(q);
    p_.velocity[i] += p_.acceleration[i] * dt;
  }
  enforce_side_walls(p_);
}

void SimulationImpl::drift(double dt) {
  const auto soil = static_cast<long>(p_.soil);
#pragma omp parallel for num_threads(threads_) schedule(static)
  for (long q = 0; q < soil; ++q) {
    const auto i = static_cast<std::size_t>(q);
    p_.position[i] += p_.velocity[i] * dt;
    p_.displacement[i] += p_.velocity[i] * dt;
  }
}

// Verlet list: rebuilt only when some particle moved more than half the skin since the last build.
void SimulationImpl::refresh_neighbours() {
  double moved2 = 0.0;
  if (listed_position_.size() == p_.real) {
    const auto real = static_cast<long>(p_.real);
#pragma omp parallel for num_threads(threads_) schedule(static) reduction(max : moved2)
    for (long q = 0; q < real; ++q) {
      const auto i = static_cast<std::size_t>(q);
      moved2 = std::max(moved2, (p_.position[i] - listed_position_[i]).squaredNorm());
    }
    if (moved2 < 0.25 * skin_ * skin_) {
      update_ghosts(p_);
      return;
    }
  }
  const double radius = kernel_.support_radius() + skin_;
  make_ghosts(p_, walls_, radius);
  // Half lists for soil (pair loops visit each pair once), full for the base (its stress).
  list_ = find_neighbours(p_.position, p_.real, radius, threads_, p_.soil);
  listed_position_.assign(p_.position.begin(), p_.position.begin() + static_cast<long>(p_.real));
  ++rebuilds_;
}

void SimulationImpl::update_stress(double dt) {
  csph_fallbacks_ += compute_velocity_gradients(p_, list_, cache_, velocity_gradient_, threads_);
  const auto soil = static_cast<long>(p_.soil);
  const double epsilon = scenario_.artificial_stress.coefficient;
#pragma omp parallel for num_threads(threads_) schedule(static)
  for (long q = 0; q < soil; ++q) {
    const auto i = static_cast<std::size_t>(q);
    const Eigen::Matrix2d& L = velocity_gradient_[i];
    p_.density[i] *= std::max(0.5, 1.0 - L.trace() * dt);  // continuity, d rho/dt = -rho div v
    const Stress rotated = p_.stress[i] + jaumann_rotation(p_.stress[i], spin(L), dt);
    const Stress trial = rotated + hooke_increment(elastic_, strain_increment(L, dt));
    const PlasticReturn r = material_.return_map(trial, p_.failed[i]);
    p_.stress[i] = r.stress;
    p_.plastic_strain[i] += r.plastic_shear;
    plastic_work_[i] += r.plastic_work * p_.mass[i] / p_.density[i];
    p_.artificial_stress[i] = artificial_stress(r.stress, p_.density[i], epsilon);
  }
}

void SimulationImpl::compute_forces(double dt, const Forcing& f) {
  const double lateral =
      scenario_.material.poisson_ratio / (1.0 - scenario_.material.poisson_ratio);
  assign_base_stress(p_, list_, kernel_, f.body, lateral, threads_);
  for (std::size_t b = p_.soil; b < p_.real; ++b)
    p_.artificial_stress[b] =
        artificial_stress(p_.stress[b], p_.density[b], scenario_.artificial_stress.coefficient);
  update_ghosts(p_);
  compute_stress_accelerations(p_, list_, cache_, momentum_, internal_, viscous_, threads_);

  const RayleighDamping& rd = scenario_.damping;
  const double loading = f.loading_damping / dt;  // seed eq. 19, 1/s
  double max_speed = 0.0;
  const auto soil = static_cast<long>(p_.soil);
#pragma omp parallel for num_threads(threads_) schedule(static) reduction(max : max_speed)
  for (long q = 0; q < soil; ++q) {
    const auto i = static_cast<std::size_t>(q);
    const Vec2& v = p_.velocity[i];
    Vec2 damping = -loading * v;
    if (f.rayleigh) {
      // alpha_R v_rel + beta_R d(f_int)/dt, the internal-force rate over the last step.
      damping += -rd.alpha * v + (rd.beta / dt) * (internal_[i] - p_.internal_acceleration[i]);
    }
    p_.internal_acceleration[i] = internal_[i];
    p_.acceleration[i] = internal_[i] + viscous_[i] + damping + f.body;
    damping_work_[i] -= p_.mass[i] * (damping + viscous_[i]).dot(v) * dt;
    max_speed = std::max(max_speed, v.norm());
  }
  enforce_side_walls(p_);
  max_speed_ = max_speed;
}

void SimulationImpl::check_stability(long step, double time) const {
  const double limit = p_wave_speed(scenario_.material);
  bool bad = !(max_speed_ <= limit);  // also catches NaN
  if (!bad) {
    for (std::size_t i = 0; i < p_.soil && !bad; ++i) bad = !p_.acceleration[i].allFinite();
  }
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
  compute_pair_cache(p_, list_, kernel_, cache_, threads_);
  compute_forces(dt, forcing);
}

double SimulationImpl::max_soil_speed() const {
  double fastest = 0.0;
  bool nan = false;
  const auto soil = static_cast<long>(p_.soil);
#pragma omp parallel for num_threads(threads_) schedule(static) reduction(max        \
                                                                          : fastest) \
    reduction(||                                                                     \
              : nan)
  for (long q = 0; q < soil; ++q) {
    const double speed = p_.velocity[static_cast<std::size_t>(q)].norm();
    nan = nan || std::isnan(speed);
    fastest = std::max(fastest, speed);
  }
  return nan ? std::numeric_limits<double>::quiet_NaN() : fastest;
}

void SimulationImpl::step(double dt, const Forcing& forcing) {
  kick(dt);
  // A runaway acceleration shows in the kicked speeds: stop before any particle moves far.
  max_speed_ = max_soil_speed();
  check_stability(steps_ + 1, time_ + dt);
  drift(dt);
  refresh_neighbours();
  compute_pair_cache(p_, list_, kernel_, cache_, threads_);
  update_stress(dt);
  compute_forces(dt, forcing);
  time_ += dt;
  ++steps_;
  check_stability(steps_, time_);
}

}  // namespace slopesph
