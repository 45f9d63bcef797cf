#include <algorithm>
#include <cmath>
#include <numeric>

#include "solver/geometry.h"
#include "solver/neighbour_search.h"
#include "solver/summary_builder.h"

namespace slopesph {

namespace {

std::size_t find_root(std::vector<std::size_t>& parent, std::size_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

// Free-surface particles: fewer than the 8 lattice neighbours of an interior particle, and not
// merely cut by the base or a side wall.
std::vector<bool> free_surface(const std::vector<Vec2>& start, const NeighbourList& lattice,
                               const BoundingBox& box, double spacing) {
  std::vector<bool> surface(start.size(), false);
  for (std::size_t i = 0; i < start.size(); ++i) {
    const bool near_wall = start[i].x() - box.min.x() < spacing ||
                           box.max.x() - start[i].x() < spacing ||
                           start[i].y() - box.min.y() < spacing;
    surface[i] = !near_wall && lattice.offsets[i + 1] - lattice.offsets[i] < 8;
  }
  return surface;
}

}  // namespace

bool slip_surface_formed(const std::vector<Vec2>& start, const std::vector<double>& plastic_strain,
                         const std::vector<bool>& on_surface, double spacing, double model_width) {
  const NeighbourList lattice = find_neighbours(start, start.size(), 1.5 * spacing, 1);
  std::vector<std::size_t> parent(start.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (std::size_t i = 0; i < start.size(); ++i) {
    if (plastic_strain[i] < kShearBandStrain) continue;
    for (std::uint32_t k = lattice.offsets[i]; k < lattice.offsets[i + 1]; ++k) {
      const std::uint32_t j = lattice.indices[k];
      if (plastic_strain[j] >= kShearBandStrain)
        parent[find_root(parent, i)] = find_root(parent, j);
    }
  }
  // Per band: the extreme x of its surface particles.
  std::vector<double> low(start.size(), INFINITY), high(start.size(), -INFINITY);
  for (std::size_t i = 0; i < start.size(); ++i) {
    if (plastic_strain[i] < kShearBandStrain || !on_surface[i]) continue;
    const std::size_t r = find_root(parent, i);
    low[r] = std::min(low[r], start[i].x());
    high[r] = std::max(high[r], start[i].x());
  }
  for (std::size_t r = 0; r < start.size(); ++r)
    if (high[r] - low[r] >= 0.25 * model_width) return true;
  return false;
}

Summary summarize(const Particles& p, const Scenario& scenario, const std::vector<Vec2>& start,
                  double /*smoothing_length*/) {
  Summary s;
  const double dp = scenario.discretization.particle_spacing;
  const double threshold = scenario.output.displacement_threshold;
  s.displacement_threshold = threshold;
  const Landmarks marks = landmarks(scenario.geometry);
  std::size_t crest = 0;
  double crest_d2 = INFINITY;
  for (std::size_t i = 0; i < p.soil; ++i) {
    const double d2 = (start[i] - marks.crest).squaredNorm();
    if (d2 < crest_d2) crest_d2 = d2, crest = i;
    const double u = p.displacement[i].norm();
    s.max_displacement = std::max(s.max_displacement, u);
    s.max_plastic_strain = std::max(s.max_plastic_strain, p.plastic_strain[i]);
    s.failed_particles += p.failed[i];
    if (u <= threshold) continue;
    s.displaced_area += dp * dp;
    // Run-out: displaced soil that started above the toe level and ended beyond the toe.
    if (marks.has_toe && start[i].y() > marks.toe.y())
      s.runout_distance = std::max(s.runout_distance, marks.toe.x() - p.position[i].x());
  }
  if (p.soil > 0) {
    s.crest_displacement_x = p.displacement[crest].x();
    s.crest_displacement_y = p.displacement[crest].y();
    s.crest_displacement = p.displacement[crest].norm();
  }
  const BoundingBox box = bounding_box(soil_polygon(scenario.geometry));
  const std::vector<double> strain(p.plastic_strain.begin(),
                                   p.plastic_strain.begin() + static_cast<long>(p.soil));
  const NeighbourList lattice = find_neighbours(start, start.size(), 1.5 * dp, 1);
  s.slip_surface_formed = slip_surface_formed(start, strain, free_surface(start, lattice, box, dp),
                                              dp, box.max.x() - box.min.x());
  return s;
}

}  // namespace slopesph
