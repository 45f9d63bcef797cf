// A laterally confined soil column (roller side walls mirror it into a laterally infinite
// layer) on the rigid base: the test bed of the verification cases.
#pragma once

#include <cmath>
#include <vector>

#include "solver/simulation_impl.h"

namespace slopesph::testing {

struct ColumnSpec {
  double width = 4.0;    // m
  double height = 20.0;  // m
  double spacing = 0.5;  // m
};

// An elastic column: strength so high that it never yields, no gravity, no viscosity.
inline Scenario elastic_column(const ColumnSpec& c) {
  Scenario s;
  s.geometry.type = Geometry::Type::polygon;
  s.geometry.vertices = {{0, 0}, {c.width, 0}, {c.width, c.height}, {0, c.height}};
  s.discretization.particle_spacing = c.spacing;
  s.materials[0].cohesion_peak = s.materials[0].cohesion_residual = 1e12;
  s.gravity_loading.gravity = 0.0;
  s.gravity_loading.duration = 0.0;
  s.ground_motion.type = GroundMotion::Type::none;
  s.ground_motion.duration = 0.0;
  s.damping = {0.0, 0.0};
  s.artificial_viscosity.alpha = s.artificial_viscosity.beta = 0.0;
  s.artificial_stress.enabled = false;
  return s;
}

// Elastic soil (strength so high that it never yields) with the artificial viscosity off: the
// conservative set-up of the energy and stability checks.
inline void make_elastic_and_inviscid(Scenario& s) {
  for (Material& m : s.materials) m.cohesion_peak = m.cohesion_residual = 1e9;  // Pa: never yields
  s.artificial_viscosity.alpha = s.artificial_viscosity.beta = 0.0;
}

// Soil particles of one lattice column (the one starting nearest to x), bottom to top.
inline std::vector<std::size_t> lattice_column(const Particles& p, double x) {
  double best = INFINITY;
  for (std::size_t i = 0; i < p.soil; ++i) best = std::min(best, std::abs(p.position[i].x() - x));
  std::vector<std::size_t> column;
  for (std::size_t i = 0; i < p.soil; ++i)
    if (std::abs(p.position[i].x() - x) <= best + 1e-9) column.push_back(i);
  std::sort(column.begin(), column.end(),
            [&](std::size_t a, std::size_t b) { return p.position[a].y() < p.position[b].y(); });
  return column;
}

// Smooth one-sided pulse sin^2(pi t / T) of duration T, peak `amplitude`.
inline double sine_squared_pulse(double t, double duration, double amplitude) {
  if (t < 0.0 || t > duration) return 0.0;
  const double s = std::sin(kPi * t / duration);
  return amplitude * s * s;
}

}  // namespace slopesph::testing
