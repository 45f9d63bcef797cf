#include "solver/highest_frequency.h"

#include <cmath>
#include <cstdint>
#include <random>

#include "solver/boundaries.h"
#include "solver/csph.h"
#include "solver/elasticity.h"
#include "solver/forces.h"
#include "solver/internal/damping_terms.h"
#include "solver/internal/pair_scratch.h"
#include "solver/kinematics.h"

namespace slopesph {

namespace {

// Uniform in [-1, 1) from the standard's fully specified 64-bit Mersenne twister, so that the
// start does not depend on the library's distributions.
double noise(std::mt19937_64& random) {
  return static_cast<double>(random() >> 11) * 0x1.0p-52 - 1.0;
}

// The start vector: the previous mode plus noise of 10 % of its typical entry (all noise when
// there is no previous mode).
std::vector<Vec2> start_vector(const std::vector<Vec2>& previous, std::size_t soil) {
  std::mt19937_64 random(20261214);
  const bool warm = previous.size() == soil;
  const double amplitude = warm ? 0.1 / std::sqrt(static_cast<double>(soil)) : 1.0;
  std::vector<Vec2> u(soil);
  for (std::size_t i = 0; i < soil; ++i) {
    const Vec2 shake(noise(random), noise(random));
    u[i] = (warm ? previous[i] : Vec2::Zero()) + amplitude * shake;
  }
  return u;
}

// The linear elastic operator of the step: acceleration = K u (see the header). It works on the
// caller's particles and pair cache, in place, to need no copy of them (a copy would be more than
// the solver's whole per-particle budget): it keeps their velocities and stresses and puts them
// back, bitwise, when it goes (48 B per particle kept aside; the artificial stress is switched off
// rather than saved).
class ElasticOperator {
 public:
  ElasticOperator(const Scenario& s, Particles& particles, const NeighbourList& list,
                  PairCache& cache, int threads, FrequencyOperator kind)
      : kind_(kind),
        beta_(s.damping.beta),
        p_(particles),
        list_(list),
        cache_(cache),
        kernel_(s.discretization.particle_spacing * s.discretization.smoothing_length_ratio),
        soils_(soil_models(s)),
        threads_(threads),
        velocity_(p_.velocity),
        stress_(p_.stress) {
    momentum_ = momentum_parameters(s);
    momentum_.viscosity_alpha = momentum_.viscosity_beta = 0.0;  // elastic forces only
    momentum_.artificial_stress = false;  // so the particles' R are not used (nor changed)
    compute_pair_cache(p_, list_, kernel_, cache_, threads_);
  }
  ~ElasticOperator() {
    p_.velocity.swap(velocity_);
    p_.stress.swap(stress_);
  }
  ElasticOperator(const ElasticOperator&) = delete;
  ElasticOperator& operator=(const ElasticOperator&) = delete;

  void apply(const std::vector<Vec2>& u, std::vector<Vec2>& ku) {
    for (std::size_t i = 0; i < p_.soil; ++i) p_.velocity[i] = u[i];  // u in the velocity slot
    for (std::size_t b = p_.soil; b < p_.real; ++b) p_.velocity[b].setZero();
    update_ghosts(p_);
    compute_velocity_gradients(p_, list_, cache_, scratch_, gradient_, threads_);
    for (std::size_t i = 0; i < p_.soil; ++i) {
      p_.stress[i] =
          hooke_increment(soils_[p_.material[i]].elastic, strain_increment(gradient_[i], 1.0));
      if (kind_ == FrequencyOperator::damping) {
        const GradientCorrection& c = p_.correction[i];
        p_.stress[i] = (damping_weight(beta_, c.xx, c.xy, c.yy) / beta_) * p_.stress[i];
      }
    }
    if (kind_ == FrequencyOperator::damping) {
      for (std::size_t b = p_.soil; b < p_.real; ++b) p_.stress[b] = Stress{};
    } else {
      assign_base_stress(p_, list_, kernel_, Vec2::Zero(), soils_, threads_);
    }
    update_ghosts(p_);
    compute_stress_accelerations(p_, list_, cache_, momentum_, scratch_, columns_, ku, viscous_,
                                 threads_);
    for (std::size_t i = 0; i < p_.soil; ++i)
      if (p_.side_fixed[i]) ku[i].x() = 0.0;  // rollers
  }

 private:
  FrequencyOperator kind_;
  double beta_;  // s, the scenario's stiffness-proportional coefficient
  Particles& p_;
  const NeighbourList& list_;
  PairCache& cache_;
  CubicSplineKernel kernel_;
  std::vector<SoilModel> soils_;
  int threads_;
  std::vector<Vec2> velocity_;  // the caller's, put back on destruction
  std::vector<Stress> stress_;
  MomentumParameters momentum_;
  std::vector<Eigen::Matrix2d> gradient_;
  std::vector<Vec2> viscous_;
  PairScratch scratch_;
  MomentumColumns columns_;
};

double squared_norm(const std::vector<Vec2>& v) {
  double sum = 0.0;
  for (const Vec2& x : v) sum += x.squaredNorm();
  return sum;
}

// One power step u <- K u / |K u|. Returns |K u| / |u| (the estimate of w^2, NaN or 0 when K u
// is) and sets `residual` = |K u / |K u| + u / |u||, zero for an eigenvector (K u = -w^2 u).
double power_step(ElasticOperator& k, std::vector<Vec2>& u, std::vector<Vec2>& ku,
                  double& residual) {
  k.apply(u, ku);
  const double u_norm2 = squared_norm(u), ku_norm2 = squared_norm(ku);
  if (!(ku_norm2 > 0.0) || !std::isfinite(ku_norm2)) return 0.0;
  const double to_unit_ku = 1.0 / std::sqrt(ku_norm2), to_unit_u = 1.0 / std::sqrt(u_norm2);
  double residual2 = 0.0;
  for (std::size_t i = 0; i < u.size(); ++i) {
    residual2 += (ku[i] * to_unit_ku + u[i] * to_unit_u).squaredNorm();
    u[i] = ku[i] * to_unit_ku;
  }
  residual = std::sqrt(residual2);
  return std::sqrt(ku_norm2 / u_norm2);
}

}  // namespace

FrequencyEstimate highest_elastic_frequency(const Scenario& scenario, Particles& particles,
                                            const NeighbourList& list, PairCache& cache,
                                            const std::vector<Vec2>& start, int iterations,
                                            int threads, FrequencyOperator kind) {
  FrequencyEstimate e;
  if (particles.soil == 0) return e;
  if (kind == FrequencyOperator::damping && !(scenario.damping.beta > 0.0)) return e;
  ElasticOperator k(scenario, particles, list, cache, threads, kind);
  std::vector<Vec2> u = start_vector(start, particles.soil), ku(particles.soil);
  for (std::size_t i = 0; i < u.size(); ++i)
    if (particles.side_fixed[i]) u[i].x() = 0.0;
  double w2 = 0.0;  // 1/s^2
  while (e.iterations < iterations) {
    ++e.iterations;
    w2 = power_step(k, u, ku, e.residual);
    if (!(w2 > 0.0)) return FrequencyEstimate{};  // no stiffness: no estimate
    // Converged: on the seed slope after ~250 iterations from a random start (0.5 and 0.25 m).
    if (e.residual < kFrequencyConverged) break;
  }
  e.omega = std::sqrt(w2);
  e.mode = std::move(u);
  return e;
}

}  // namespace slopesph
