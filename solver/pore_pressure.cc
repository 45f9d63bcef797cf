#include "solver/pore_pressure.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace slopesph {

namespace {

// The segment of the line over x: vertices [k, k + 1], k = 0 left of the first vertex and the
// last segment right of the last (whose heights are then held level).
std::size_t segment_over(const std::vector<Vec2>& v, double x) {
  const auto right = std::upper_bound(v.begin(), v.end(), x,
                                      [](double value, const Vec2& p) { return value < p.x(); });
  const auto k = static_cast<std::size_t>(std::max<long>(0, (right - v.begin()) - 1));
  return std::min(k, v.size() - 2);
}

// cos^2 of the inclination of the segment over x (parallel_seepage); 1 beyond the ends, where
// the line is held level.
double head_factor(const WaterTable& water, double x) {
  const std::vector<Vec2>& v = water.vertices;
  if (water.head == WaterTable::Head::hydrostatic || v.size() < 2) return 1.0;
  if (x < v.front().x() || x > v.back().x()) return 1.0;
  const std::size_t k = segment_over(v, x);
  const Vec2 d = v[k + 1] - v[k];
  return d.x() * d.x() / d.squaredNorm();
}

}  // namespace

double phreatic_height(const WaterTable& water, double x) {
  const std::vector<Vec2>& v = water.vertices;
  if (v.empty()) return -std::numeric_limits<double>::infinity();
  if (x <= v.front().x()) return v.front().y();
  if (x >= v.back().x()) return v.back().y();
  const std::size_t k = segment_over(v, x);
  const double t = (x - v[k].x()) / (v[k + 1].x() - v[k].x());
  return v[k].y() + t * (v[k + 1].y() - v[k].y());
}

double pressure_head(const WaterTable& water, const Vec2& point) {
  if (water.vertices.empty()) return 0.0;
  const double depth = phreatic_height(water, point.x()) - point.y();  // m below the line
  if (!(depth > 0.0)) return 0.0;
  return depth * head_factor(water, point.x());
}

double density_at_start(const Material& m, const WaterTable& water, const Vec2& point) {
  return point.y() < phreatic_height(water, point.x()) ? saturated_density(m) : m.density;
}

void assign_pore_pressures(Particles& p, const WaterTable& water, double gravity, int threads) {
  if (water.vertices.empty()) return;  // stays zero, as resize_particles left it
  const auto real = static_cast<long>(p.real);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (long q = 0; q < real; ++q) {
    const auto i = static_cast<std::size_t>(q);
    p.pore_pressure[i] = pore_pressure_at(water, gravity, p.position[i]);
  }
  for (std::size_t g = 0; g < p.ghost_source.size(); ++g)
    p.pore_pressure[p.real + g] = p.pore_pressure[p.ghost_source[g]];
}

}  // namespace slopesph
