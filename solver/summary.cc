#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <queue>
#include <utility>

#include "solver/geometry.h"
#include "solver/neighbour_search.h"
#include "solver/summary_builder.h"

namespace slopesph {

namespace {

// Lattice neighbours at the start of shaking: the 8 of an interior particle (diagonals at
// sqrt(2) dp), none of the next ring (2 dp).
NeighbourList lattice_neighbours(const std::vector<Vec2>& start, double spacing) {
  return find_neighbours(start, start.size(), 1.5 * spacing, 1);
}

std::size_t find_root(std::vector<std::size_t>& parent, std::size_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

// The particles reached from `seeds` through lattice neighbours for which `member` holds.
std::vector<std::size_t> connected_from(const std::vector<std::size_t>& seeds,
                                        const NeighbourList& lattice,
                                        const std::function<bool(std::size_t)>& member) {
  std::vector<bool> seen(lattice.query_count(), false);
  std::vector<std::size_t> found;
  for (std::size_t seed : seeds) seen[seed] = true, found.push_back(seed);
  for (std::size_t next = 0; next < found.size(); ++next) {
    const std::size_t i = found[next];
    for (std::uint32_t k = lattice.offsets[i]; k < lattice.offsets[i + 1]; ++k) {
      const std::uint32_t j = lattice.indices[k];
      if (!seen[j] && member(j)) seen[j] = true, found.push_back(j);
    }
  }
  return found;
}

// m, the shortest path through the band (lattice steps of their length) from any of `sources`;
// infinity outside the band and where it cannot be reached (Dijkstra).
std::vector<double> distances_through(const std::vector<Vec2>& start, const NeighbourList& lattice,
                                      const std::vector<bool>& in_band,
                                      const std::vector<std::size_t>& sources) {
  std::vector<double> distance(start.size(), INFINITY);
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  for (std::size_t s : sources) distance[s] = 0.0, queue.emplace(0.0, s);
  while (!queue.empty()) {
    const auto [d, i] = queue.top();
    queue.pop();
    if (d > distance[i]) continue;
    for (std::uint32_t k = lattice.offsets[i]; k < lattice.offsets[i + 1]; ++k) {
      const std::uint32_t j = lattice.indices[k];
      const double through = d + (start[j] - start[i]).norm();
      if (in_band[j] && through < distance[j]) distance[j] = through, queue.emplace(through, j);
    }
  }
  return distance;
}

struct WeightedCentroid {
  Vec2 sum = Vec2::Zero();
  double weight = 0.0;
  void add(const Vec2& x, double w) { sum += w * x, weight += w; }
  Vec2 value() const { return sum / weight; }
};

Vec2 nearest_on_outline(const Vec2& x, const Polygon& outline) {
  Vec2 nearest = x;
  double best = INFINITY;
  for (std::size_t e = 0; e < outline.size(); ++e) {
    const Vec2& a = outline[e];
    const Vec2 edge = outline[(e + 1) % outline.size()] - a;
    if (edge.squaredNorm() == 0.0) continue;  // a repeated vertex
    const double t = std::clamp((x - a).dot(edge) / edge.squaredNorm(), 0.0, 1.0);
    const Vec2 on_edge = a + t * edge;
    if ((x - on_edge).norm() < best) best = (x - on_edge).norm(), nearest = on_edge;
  }
  return nearest;
}

// The band's two exits: its exit particles connected to its exit particle of lowest x, and to
// that of highest x. A band that runs along the surface from one to the other: those two alone.
// Both empty when the band has no exit particle.
struct BandEnds {
  std::vector<std::size_t> low, high;
};

BandEnds band_ends(const std::vector<Vec2>& start, const std::vector<bool>& in_band,
                   const std::vector<bool>& exits, const std::vector<std::size_t>& band,
                   const NeighbourList& lattice) {
  std::size_t first = start.size(), last = start.size();
  for (std::size_t i : band) {
    if (!exits[i]) continue;
    if (first == start.size() || start[i].x() < start[first].x()) first = i;
    if (last == start.size() || start[i].x() > start[last].x()) last = i;
  }
  if (first == start.size()) return {};
  const auto exit_of_band = [&](std::size_t i) { return in_band[i] && exits[i]; };
  BandEnds ends{connected_from({first}, lattice, exit_of_band),
                connected_from({last}, lattice, exit_of_band)};
  if (std::find(ends.low.begin(), ends.low.end(), last) != ends.low.end()) ends = {{first}, {last}};
  return ends;
}

// The band cut across into slices `width` long (m) in each particle's position along it: half
// the difference of its distances through the band from the two ends. `of` gives each band
// particle's slice, `centroids` each slice's centroid weighted by plastic strain (weight 0: no
// particle), in order from the low end.
struct Slices {
  std::vector<std::size_t> of;
  std::vector<WeightedCentroid> centroids;
};

Slices slice_along(const std::vector<Vec2>& start, const std::vector<double>& plastic_strain,
                   const std::vector<std::size_t>& band, const std::vector<bool>& in_band,
                   const BandEnds& ends, const NeighbourList& lattice, double width) {
  const std::vector<double> from_low = distances_through(start, lattice, in_band, ends.low);
  const std::vector<double> from_high = distances_through(start, lattice, in_band, ends.high);
  const auto along = [&](std::size_t i) { return 0.5 * (from_low[i] - from_high[i]); };  // m
  double lowest = INFINITY;
  for (std::size_t i : band)
    if (std::isfinite(along(i))) lowest = std::min(lowest, along(i));
  Slices slices{std::vector<std::size_t>(start.size(), 0), {}};
  for (std::size_t i : band) {
    if (!std::isfinite(along(i))) continue;  // not connected to the ends
    const auto k = static_cast<std::size_t>(std::floor((along(i) - lowest) / width));
    if (k >= slices.centroids.size()) slices.centroids.resize(k + 1);
    slices.centroids[k].add(start[i], plastic_strain[i]);
    slices.of[i] = k;
  }
  return slices;
}

}  // namespace

std::vector<bool> band_exits(const std::vector<Vec2>& start, const ModelDomain& domain) {
  const NeighbourList lattice = lattice_neighbours(start, domain.spacing);
  std::vector<bool> exits(start.size(), false);
  for (std::size_t i = 0; i < start.size(); ++i) {
    const bool on_base = start[i].y() - domain.base_top_y < domain.spacing;
    const bool open = lattice.offsets[i + 1] - lattice.offsets[i] < 8;
    exits[i] = on_side_column(domain, start[i].x()) || (!on_base && open);
  }
  return exits;
}

std::vector<std::size_t> slip_band(const std::vector<Vec2>& start,
                                   const std::vector<double>& plastic_strain,
                                   const std::vector<bool>& exits, double spacing,
                                   double model_width) {
  const NeighbourList lattice = lattice_neighbours(start, spacing);
  const auto sheared = [&](std::size_t i) { return plastic_strain[i] >= kShearBandStrain; };
  std::vector<std::size_t> parent(start.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (std::size_t i = 0; i < start.size(); ++i) {
    if (!sheared(i)) continue;
    for (std::uint32_t k = lattice.offsets[i]; k < lattice.offsets[i + 1]; ++k)
      if (sheared(lattice.indices[k]))
        parent[find_root(parent, i)] = find_root(parent, lattice.indices[k]);
  }
  // Per band: the extreme x of its exit particles.
  std::vector<double> low(start.size(), INFINITY), high(start.size(), -INFINITY);
  for (std::size_t i = 0; i < start.size(); ++i) {
    if (!sheared(i) || !exits[i]) continue;
    const std::size_t r = find_root(parent, i);
    low[r] = std::min(low[r], start[i].x());
    high[r] = std::max(high[r], start[i].x());
  }
  std::size_t widest = start.size();
  for (std::size_t r = 0; r < start.size(); ++r) {
    const bool crosses = high[r] - low[r] >= 0.25 * model_width;
    if (crosses && (widest == start.size() || high[r] - low[r] > high[widest] - low[widest]))
      widest = r;
  }
  std::vector<std::size_t> band;
  for (std::size_t i = 0; i < start.size() && widest < start.size(); ++i)
    if (sheared(i) && find_root(parent, i) == widest) band.push_back(i);
  return band;
}

bool slip_surface_formed(const std::vector<Vec2>& start, const std::vector<double>& plastic_strain,
                         const std::vector<bool>& exits, double spacing, double model_width) {
  return !slip_band(start, plastic_strain, exits, spacing, model_width).empty();
}

std::vector<Vec2> slip_surface_polyline(const std::vector<Vec2>& start,
                                        const std::vector<double>& plastic_strain,
                                        const std::vector<std::size_t>& band,
                                        const std::vector<bool>& exits, const Polygon& outline,
                                        double spacing) {
  std::vector<bool> in_band(start.size(), false);
  for (std::size_t i : band) in_band[i] = true;
  const NeighbourList lattice = lattice_neighbours(start, spacing);
  const BandEnds ends = band_ends(start, in_band, exits, band, lattice);
  if (ends.low.empty()) return {};
  const Slices slices = slice_along(start, plastic_strain, band, in_band, ends, lattice,
                                    kSlipSliceSpacings * spacing);
  // Each exit from its particles in the slice at its end: a band that runs along the surface or
  // up a wall comes out at the end of that stretch, not at its middle.
  const auto exit_point = [&](const std::vector<std::size_t>& group, bool high) {
    std::size_t end = slices.of[group.front()];
    for (std::size_t i : group)
      end = high ? std::max(end, slices.of[i]) : std::min(end, slices.of[i]);
    WeightedCentroid c;
    for (std::size_t i : group)
      if (slices.of[i] == end) c.add(start[i], plastic_strain[i]);
    return nearest_on_outline(c.value(), outline);
  };
  std::vector<Vec2> polyline{exit_point(ends.low, false)};
  for (const WeightedCentroid& slice : slices.centroids)
    if (slice.weight > 0.0) polyline.push_back(slice.value());
  polyline.push_back(exit_point(ends.high, true));
  if (polyline.front().x() > polyline.back().x()) std::reverse(polyline.begin(), polyline.end());
  return polyline;
}

double wall_clearance(const std::vector<Vec2>& polyline, const SideWalls& walls) {
  if (polyline.empty()) return std::numeric_limits<double>::quiet_NaN();
  double clearance = INFINITY;
  for (const Vec2& x : polyline)
    clearance = std::min({clearance, x.x() - walls.left, walls.right - x.x()});
  return std::max(clearance, 0.0);  // an outline vertex may lie up to dp/2 past a wall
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
    s.sheared_1pct.particles += p.plastic_strain[i] > kShearedStrainLow;
    s.sheared_10pct.particles += p.plastic_strain[i] > kShearedStrainHigh;
    s.failed_particles += p.failed[i];
    if (u <= threshold) continue;
    s.displaced_area += dp * dp;
    // Run-out: displaced soil that started above the toe level and ended beyond the toe.
    if (marks.has_toe && start[i].y() > marks.toe.y())
      s.runout_distance = std::max(s.runout_distance, marks.toe.x() - p.position[i].x());
  }
  s.sheared_1pct.area = static_cast<double>(s.sheared_1pct.particles) * dp * dp;
  s.sheared_10pct.area = static_cast<double>(s.sheared_10pct.particles) * dp * dp;
  if (p.soil > 0) {
    s.crest_displacement_x = p.displacement[crest].x();
    s.crest_displacement_y = p.displacement[crest].y();
    s.crest_displacement = p.displacement[crest].norm();
    s.crest_point = start[crest];
  }
  const ModelDomain domain = model_domain(scenario);
  const std::vector<double> strain(p.plastic_strain.begin(),
                                   p.plastic_strain.begin() + static_cast<long>(p.soil));
  const std::vector<bool> exits = band_exits(start, domain);
  const std::vector<std::size_t> band =
      slip_band(start, strain, exits, dp, domain.walls.right - domain.walls.left);
  s.slip_surface_formed = !band.empty();
  s.slip_surface =
      slip_surface_polyline(start, strain, band, exits, soil_polygon(scenario.geometry), dp);
  if (!s.slip_surface.empty()) {
    s.slip_surface_exits[0] = s.slip_surface.front();
    s.slip_surface_exits[1] = s.slip_surface.back();
  }
  s.slip_surface_wall_clearance = wall_clearance(s.slip_surface, domain.walls);
  return s;
}

}  // namespace slopesph
