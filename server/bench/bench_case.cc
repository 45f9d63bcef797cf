#include "server/bench/bench_case.h"

#include <cmath>
#include <cstring>
#include <map>
#include <random>

#include "solver/damping.h"
#include "solver/elasticity.h"
#include "solver/geometry.h"
#include "solver/ground_motion.h"

namespace slopesph::bench {

namespace {

constexpr double kShakingStart = 5.0;  // s into shaking: past the 2 s ramp, full 600 gal

}  // namespace

double spacing_for(long particles, const Scenario& base) {
  // soil area / dp^2 + layers * width / dp = N, solved for dp.
  const Polygon polygon = soil_polygon(base.geometry);
  const double area = std::abs(signed_area(polygon));
  const BoundingBox box = bounding_box(polygon);
  const double line = base.discretization.boundary_layers * (box.max.x() - box.min.x());
  const double n = static_cast<double>(particles);
  return (line + std::sqrt(line * line + 4.0 * n * area)) / (2.0 * n);
}

Scenario bench_scenario(double spacing) {
  Scenario s;
  s.name = "bench-default-slope";
  s.discretization.particle_spacing = spacing;
  s.damping = rayleigh_from_ratio(0.05, 1.0, 10.0);
  return s;
}

void prepare_shaking_state(SimulationImpl& sim) {
  Particles& p = sim.particles();
  const Scenario& s = sim.scenario();
  const double dp = s.discretization.particle_spacing;
  const double k0 = lateral_stress_ratio(s.materials[0]);
  std::map<long, double> top;  // lattice column -> highest soil particle, m
  auto column = [&](std::size_t i) { return std::lround(std::floor(p.position[i].x() / dp)); };
  for (std::size_t i = 0; i < p.soil; ++i) {
    auto [it, fresh] = top.try_emplace(column(i), p.position[i].y());
    if (!fresh) it->second = std::max(it->second, p.position[i].y());
  }
  std::mt19937_64 random(20261214);
  std::uniform_real_distribution<double> noise(-1e-3, 1e-3);  // m/s
  for (std::size_t i = 0; i < p.soil; ++i) {
    const double depth = top[column(i)] + 0.5 * dp - p.position[i].y();
    const double vertical = -p.density[i] * s.gravity_loading.gravity * depth;  // Pa
    p.stress[i] = {k0 * vertical, vertical, k0 * vertical, 0.0};
    const double wave = 0.05 * std::sin(2.0 * kPi * p.position[i].y() / 20.0);  // m/s
    p.velocity[i] = {wave + noise(random), noise(random)};
  }
}

ShakingDriver::ShakingDriver(SimulationImpl& sim) : sim_(sim), time_(kShakingStart) {}

Forcing ShakingDriver::forcing_at(double t) const {
  const Scenario& s = sim_.scenario();
  return {Vec2(-base_acceleration(s.ground_motion, t), -s.gravity_loading.gravity), 0.0, true};
}

// The step of a real run's shaking: the damped limit of the measured highest frequency, measured
// when the shaking starts (simulation_run.cc; its re-measurement every 2,000 steps, ~1 % of a
// run, is not in the timed steps).
void ShakingDriver::first_evaluation() {
  sim_.measure_highest_frequency(300);
  sim_.evaluate(sim_.stable_step(true), forcing_at(time_));
}

void ShakingDriver::steps(long count) {
  for (long k = 0; k < count; ++k) {
    const double dt = sim_.stable_step(true);
    sim_.step(dt, forcing_at(time_ + dt));
    time_ += dt;
  }
}

void ShakingDriver::undamped_step() {
  const double dt = sim_.stable_step(false);
  Forcing forcing = forcing_at(time_ + dt);
  forcing.rayleigh = false;
  sim_.step(dt, forcing);
  time_ += dt;
}

std::uint64_t state_checksum(const Particles& p) {
  std::uint64_t hash = 14695981039346656037ull;
  auto mix = [&](const void* data, std::size_t bytes) {
    const auto* b = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < bytes; ++k) hash = (hash ^ b[k]) * 1099511628211ull;
  };
  for (std::size_t i = 0; i < p.real; ++i) {
    mix(p.position[i].data(), 2 * sizeof(double));
    mix(p.velocity[i].data(), 2 * sizeof(double));
    mix(p.acceleration[i].data(), 2 * sizeof(double));
    const double s[4] = {p.stress[i].xx, p.stress[i].yy, p.stress[i].zz, p.stress[i].xy};
    mix(s, sizeof s);
  }
  return hash;
}

}  // namespace slopesph::bench
