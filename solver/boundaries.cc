#include "solver/boundaries.h"

#include "solver/csph.h"
#include "solver/internal/tensor_forms.h"
#include "solver/kinematics.h"
#include "solver/pore_pressure.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace slopesph {

void make_ghosts(Particles& p, const SideWalls& walls, double range) {
  p.ghost_source.clear();
  p.ghost_offset.clear();
  const double width = walls.right - walls.left;
  auto add = [&](std::size_t source, double offset) {
    p.ghost_source.push_back(static_cast<std::uint32_t>(source));
    p.ghost_offset.push_back(offset);
  };
  for (std::size_t i = 0; i < p.real; ++i) {
    const double x = p.position[i].x();
    // A particle near the left wall is imaged beyond it (mirror) or beyond the right wall (shift).
    if (x - walls.left < range) add(i, p.mirror_ghosts ? walls.left : width);
    if (walls.right - x < range) add(i, p.mirror_ghosts ? walls.right : -width);
  }
  resize_particles(p, p.real + p.ghost_source.size());
  update_ghosts(p);
}

void update_ghosts(Particles& p) {
  for (std::size_t g = 0; g < p.ghost_source.size(); ++g) {
    const std::size_t k = p.real + g, s = p.ghost_source[g];
    const double offset = p.ghost_offset[g];
    p.density[k] = p.density[s];
    p.mass[k] = p.mass[s];
    p.pore_pressure[k] = p.pore_pressure[s];
    if (p.mirror_ghosts) {
      p.position[k] = {2.0 * offset - p.position[s].x(), p.position[s].y()};
      p.velocity[k] = {-p.velocity[s].x(), p.velocity[s].y()};
      p.stress[k] = mirrored(p.stress[s]);
      p.artificial_stress[k] = mirrored(p.artificial_stress[s]);
      p.correction[k] = mirrored(p.correction[s]);
    } else {
      p.position[k] = {p.position[s].x() + offset, p.position[s].y()};
      p.velocity[k] = p.velocity[s];
      p.stress[k] = p.stress[s];
      p.artificial_stress[k] = p.artificial_stress[s];
      p.correction[k] = p.correction[s];
    }
  }
}

void assign_base_stress(Particles& p, const NeighbourList& list, const CubicSplineKernel& kernel,
                        const Vec2& body, const std::vector<SoilModel>& soils, int threads) {
  const auto first = static_cast<long>(p.soil), last = static_cast<long>(p.real);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (long q = first; q < last; ++q) {
    const auto b = static_cast<std::size_t>(q);
    Stress weighted;
    double weights = 0.0;
    for (std::uint32_t k = list.offsets[b]; k < list.offsets[b + 1]; ++k) {
      const std::uint32_t j = list.indices[k];
      const std::size_t source = j < p.real ? j : p.ghost_source[j - p.real];
      if (source >= p.soil) continue;  // base, or a base particle's ghost
      const double lateral_ratio = soils[p.material[source]].lateral_ratio;
      const double w =
          p.mass[j] / p.density[j] * kernel.value((p.position[b] - p.position[j]).norm());
      // Equilibrium d(sigma_yy)/dy = -rho b_y, d(sigma_xy)/dy = -rho b_x over the depth below j,
      // of the total stress; the effective stress sigma' = sigma + u I gains the total increment
      // plus that of the pore pressure (pore_pressure.h), and K0 spreads the effective one.
      const double dy = p.position[b].y() - p.position[j].y();
      const double d_u = p.pore_pressure[b] - p.pore_pressure[j];
      const double d_yy = -p.density[j] * body.y() * dy + d_u;
      const double d_xy = -p.density[j] * body.x() * dy;
      const Stress& s = p.stress[j];
      const Stress extrapolated{s.xx + lateral_ratio * d_yy, s.yy + d_yy,
                                s.zz + lateral_ratio * d_yy, s.xy + d_xy};
      weighted = weighted + w * extrapolated;
      weights += w;
    }
    p.stress[b] = shepard_average(weighted, weights, Stress{});
  }
}

std::vector<Stress> overburden_per_gravity(const Particles& p, double spacing,
                                           const std::vector<SoilModel>& soils,
                                           const WaterTable& water) {
  // Columns by lattice index: the base lattice shares the soil's columns (geometry.h).
  std::map<long, double> weight;  // kg/m^2 of soil above, per column
  std::map<long, std::size_t> lowest;
  auto column = [&](const Vec2& x) { return std::lround(x.x() / spacing); };
  for (std::size_t j = 0; j < p.soil; ++j) {
    const long c = column(p.position[j]);
    weight[c] += p.density[j] * spacing;
    const auto it = lowest.find(c);
    if (it == lowest.end() || p.position[j].y() < p.position[it->second].y()) lowest[c] = j;
  }
  std::vector<Stress> out(p.real, Stress{});
  for (std::size_t b = p.soil; b < p.real; ++b) {
    const auto it = lowest.find(column(p.position[b]));
    if (it == lowest.end()) continue;  // no soil above: as a Shepard average of nothing
    const std::size_t j = it->second;
    const double below = p.position[j].y() - 0.5 * spacing - p.position[b].y();
    const double u = pore_pressure_at(water, 1.0, p.position[b]);  // per unit gravity
    const double yy = u - (weight[it->first] + p.density[j] * below);
    const double lateral = soils[p.material[j]].lateral_ratio * yy;
    out[b] = {lateral, yy, lateral, 0.0};
  }
  return out;
}

void relax_base_stress(Particles& p, const NeighbourList& list, const CubicSplineKernel& kernel,
                       const Vec2& body, const std::vector<SoilModel>& soils,
                       const std::vector<Stress>& overburden, double gravity_increment, double dt,
                       double relaxation, std::vector<Stress>& target, int threads) {
  // `target` holds the stresses with the load's increment while the extrapolation overwrites them.
  target.resize(p.real - p.soil);
  for (std::size_t b = p.soil; b < p.real; ++b)
    target[b - p.soil] = p.stress[b] + gravity_increment * overburden[b];
  assign_base_stress(p, list, kernel, body, soils, threads);
  const double w = std::min(1.0, dt / relaxation);
  for (std::size_t b = p.soil; b < p.real; ++b) {
    const Stress& current = target[b - p.soil];
    p.stress[b] = current + w * (p.stress[b] + (-1.0) * current);
  }
}

namespace {

// V sigma : L for a symmetric sigma (W/m; plane strain: no zz power).
double stress_power(double volume, double xx, double xy, double yy, const Eigen::Matrix2d& L) {
  return volume * (xx * L(0, 0) + xy * (L(0, 1) + L(1, 0)) + yy * L(1, 1));
}

}  // namespace

BaseStressPower advance_base_stress(Particles& p, const NeighbourList& list,
                                    const CubicSplineKernel& kernel,
                                    const std::vector<SoilModel>& soils, double dt, int threads,
                                    double damping_weight, std::vector<Stress>* damping_stress) {
  const auto first = static_cast<long>(p.soil), last = static_cast<long>(p.real);
  std::vector<double> power(p.real - p.soil, 0.0), damping(power.size(), 0.0);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (long q = first; q < last; ++q) {
    const auto b = static_cast<std::size_t>(q);
    const Eigen::Matrix2d L = base_velocity_gradient(p, list, kernel, b);
    const Stress before = p.stress[b];
    const Stress increment = hooke_increment(soils[p.material[b]].elastic, strain_increment(L, dt));
    p.stress[b] = before + jaumann_rotation(before, spin(L), dt) + increment;
    // V sigma : L at the step's middle, the stress averaged over it: the total stress, which the
    // momentum equation takes (the base's pore pressure is constant while it shakes).
    const Stress& after = p.stress[b];
    const double u = p.pore_pressure[b], volume = p.mass[b] / p.density[b];
    power[b - p.soil] = stress_power(volume, 0.5 * (before.xx + after.xx) - u,
                                     0.5 * (before.xy + after.xy),
                                     0.5 * (before.yy + after.yy) - u, L);
    if (damping_weight > 0.0 && damping_stress) {
      const Stress d = damping_weight * increment;
      (*damping_stress)[b - p.soil] = d;
      damping[b - p.soil] = stress_power(volume, d.xx, d.xy, d.yy, L);
    }
  }
  BaseStressPower total;  // in particle order: the same for any thread count
  for (double w : power) total.stress += w;
  for (double w : damping) total.damping += w;
  return total;
}

Eigen::Matrix2d base_velocity_gradient(const Particles& p, const NeighbourList& list,
                                       const CubicSplineKernel& kernel, std::size_t b) {
  Eigen::Matrix2d L = Eigen::Matrix2d::Zero();
  for (std::uint32_t k = list.offsets[b]; k < list.offsets[b + 1]; ++k) {
    const std::uint32_t j = list.indices[k];
    const Vec2 xbj = p.position[b] - p.position[j];
    const double r = xbj.norm();
    if (r >= kernel.support_radius()) continue;
    L += p.mass[j] / p.density[j] * (p.velocity[j] - p.velocity[b]) *
         kernel.gradient(xbj, r).transpose();
  }
  return L;
}

void enforce_side_walls(Particles& p) {
  for (std::size_t i = 0; i < p.soil; ++i) hold_on_side_wall(p, i);
}

}  // namespace slopesph
