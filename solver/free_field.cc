#include "solver/free_field.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "solver/compliant_base.h"
#include "solver/damping.h"
#include "solver/elasticity.h"
#include "solver/internal/stress_terms.h"
#include "solver/internal/tensor_forms.h"
#include "solver/materials.h"

namespace slopesph {

namespace {

// T = sigma C of particle i (forces.h), sigma the total stress of the effective one given
// (pore_pressure.h).
Eigen::Matrix2d corrected(const Particles& p, std::size_t i, const Stress& stress) {
  return total_stress_of(stress, p.pore_pressure[i]).in_plane() * matrix(p.correction[i]);
}

double volume(const Particles& p, std::size_t i) { return p.mass[i] / p.density[i]; }

// The side (0 left, 1 right) a ghost belongs to, -1 when it is not a free-field ghost: of soil,
// or of the base when `base` (a compliant base, whose columns move).
int free_field_side(const Particles& p, std::size_t g, const FreeFieldSide (&sides)[2],
                    bool base) {
  if (p.ghost_source[g] >= p.soil && !base) return -1;
  for (int s = 0; s < 2; ++s)
    if (sides[s].active() && p.ghost_offset[g] == sides[s].wall) return s;
  return -1;
}

// Calls visit(g, j, xij, r) for each ghost partner j of real particle i within the support.
template <typename Visit>
void for_each_ghost_partner(const Particles& p, const NeighbourList& list,
                            const CubicSplineKernel& kernel, std::size_t i, Visit&& visit) {
  for (std::uint32_t k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
    const std::uint32_t j = list.indices[k];
    if (j < p.real) continue;
    const Vec2 xij = p.position[i] - p.position[j];
    const double r = xij.norm();
    if (r >= kernel.support_radius() || r <= 0.0) continue;
    visit(j, xij, r);
  }
}

void append(std::vector<double>& out, const std::vector<double>& values) {
  out.push_back(static_cast<double>(values.size()));
  out.insert(out.end(), values.begin(), values.end());
}

// Reads a vector written by append; throws on a snapshot that ends early.
std::vector<double> take(const std::vector<double>& s, std::size_t& at) {
  if (at >= s.size()) throw std::invalid_argument("the snapshot's free-field state is truncated");
  const auto n = static_cast<std::size_t>(s[at++]);
  if (at + n > s.size())
    throw std::invalid_argument("the snapshot's free-field state is truncated");
  std::vector<double> values(s.begin() + static_cast<long>(at),
                             s.begin() + static_cast<long>(at + n));
  at += n;
  return values;
}

// How far below the soil the column's base node sits, in spacings: where the SPH base moves the
// lattice layer. The rigid base pins it at its first row, dp / 2 below the soil (the lattice
// layer is a shear beam dp / 2 taller, docs/validation.md). A compliant base's columns move as
// strips that meet the soil through their first two rows (dp / 2 and 3 dp / 2 below it, within
// the lowest soil row's kernel support 2h): the node sits midway, 1 dp below the soil. Measured
// on a level layer (free_field_absorbing_test): narrow and wide domains differ by 0.6 % with it,
// by 2.7 % with the node at the first row, by 1.3 % at 1.25 dp.
double base_node_depth(const Scenario& scenario) {
  return scenario.base.type == BaseBoundary::Type::compliant ? 1.0 : 0.5;
}

// rho_b c_s of a compliant base's half-space under the column at x (Pa s/m; compliant_base.h,
// the base particles' material is the lowest soil's there), 0 on the rigid base.
double base_impedance(const Scenario& scenario, double x, const ModelDomain& domain) {
  if (scenario.base.type != BaseBoundary::Type::compliant) return 0.0;
  const Material& soil =
      scenario.materials[material_at(scenario, Vec2(x, domain.base_top_y + 0.5 * domain.spacing))];
  const Material m = half_space(scenario.base, soil);
  return m.density * shear_wave_speed(m);
}

}  // namespace

Stress FreeFieldSide::static_stress_at(double y) const {
  if (profile_y.empty()) return {};
  if (y <= profile_y.front()) return profile.front();
  if (y >= profile_y.back()) return profile.back();
  const auto above = static_cast<std::size_t>(
      std::upper_bound(profile_y.begin(), profile_y.end(), y) - profile_y.begin());
  const double w = (y - profile_y[above - 1]) / (profile_y[above] - profile_y[above - 1]);
  return (1.0 - w) * profile[above - 1] + w * profile[above];
}

void FreeFieldSides::build_column(const Scenario& scenario, const ModelDomain& domain,
                                  FreeFieldSide& side, double top) {
  const double dp = domain.spacing;
  const double bottom = domain.base_top_y - base_node_depth(scenario) * dp;
  const auto n = static_cast<std::size_t>(std::max(1.0, std::ceil((top - bottom) / dp - 1e-9)));
  const double dz = (top - bottom) / static_cast<double>(n);
  const double x = side.wall + (side.wall == domain.walls.left ? 0.5 : -0.5) * dp;
  std::vector<ColumnCell> cells(n);
  for (std::size_t c = 0; c < n; ++c) {
    const double y = bottom + (static_cast<double>(c) + 0.5) * dz;
    // Below the soil (the base's half row) the lowest soil's material, as the base takes it.
    const Material& m =
        scenario
            .materials[material_at(scenario, Vec2(x, std::max(y, domain.base_top_y + 0.5 * dp)))];
    const Stress s = side.static_stress_at(y);
    cells[c] = {
        m.density, elastic_constants(m).shear, s.xy,
        mohr_coulomb_shear_limit(s.xx, s.yy, m.cohesion_peak, m.friction_angle_peak),
        mohr_coulomb_shear_limit(s.xx, s.yy, m.cohesion_residual, m.friction_angle_residual)};
  }
  side.column = FreeFieldColumn(bottom, top, std::move(cells), base_impedance(scenario, x, domain));
  side.listed_displacement.assign(n + 1, 0.0);
}

void FreeFieldSides::build_sides(const Scenario& scenario, const ModelDomain& domain,
                                 const Particles& p) {
  compliant_base_ = scenario.base.type == BaseBoundary::Type::compliant;
  sides_[0].wall = domain.walls.left;
  sides_[1].wall = domain.walls.right;
  for (int s = 0; s < 2; ++s) {
    FreeFieldSide& side = sides_[s];
    for (std::uint32_t i = 0; i < p.soil; ++i) {
      const double x = p.position[i].x();
      const bool outer =
          s == 0 ? x - domain.walls.left < domain.spacing : domain.walls.right - x < domain.spacing;
      if (outer && p.side_fixed[i]) side.dashpots.push_back(i);
    }
    if (side.dashpots.empty()) continue;  // no soil at this wall: it stays a roller
    std::vector<std::uint32_t> by_height = side.dashpots;
    std::sort(by_height.begin(), by_height.end(), [&](std::uint32_t a, std::uint32_t b) {
      return p.position[a].y() < p.position[b].y();
    });
    for (std::uint32_t i : by_height) {
      side.profile_y.push_back(p.position[i].y());
      side.profile.push_back(mirrored(p.stress[i]));
    }
    build_column(scenario, domain, side, side.profile_y.back() + 0.5 * domain.spacing);
  }
}

void FreeFieldSides::start(const Scenario& scenario, const ModelDomain& domain, Particles& p) {
  active_ = true;
  build_sides(scenario, domain, p);
  for (const FreeFieldSide& side : sides_)
    for (std::uint32_t i : side.dashpots) p.side_fixed[i] = 0;
  dashpot_acceleration_.assign(sides_[0].dashpots.size() + sides_[1].dashpots.size(), Vec2::Zero());
  set_dashpot_rates(scenario, p, domain.spacing);
}

void FreeFieldSides::watch(const Scenario& scenario, const ModelDomain& domain,
                           const Particles& p) {
  build_sides(scenario, domain, p);
  watching_ = sides_[0].active() || sides_[1].active();
}

void FreeFieldSides::advance_watched(const Scenario& scenario, double dt, double body_x,
                                     bool rayleigh) {
  // The model's stable step at rest with the columns' highest frequency 2 Vs / dz (damping.h):
  // its CFL part is far below the columns' dz / Vs, its damped part is theirs.
  const double limit = stable_time_step(scenario, 0.0, rayleigh, highest_frequency());
  const int steps = std::max(1, static_cast<int>(std::ceil(dt / limit)));
  const RayleighDamping& damping = scenario.damping;
  const double h = dt / steps;
  for (int k = 0; k < steps; ++k) {
    kick(h);
    drift(h);
    accelerate(body_x, damping, rayleigh, h);
  }
}

void FreeFieldSides::kick(double dt) {
  for (FreeFieldSide& s : sides_) s.column.kick(dt);
}
void FreeFieldSides::drift(double dt) {
  for (FreeFieldSide& s : sides_) s.column.drift(dt);
}
void FreeFieldSides::accelerate(double body_x, const RayleighDamping& damping, bool rayleigh,
                                double dt) {
  for (FreeFieldSide& s : sides_) s.column.accelerate(body_x, damping, rayleigh, dt);
}

void FreeFieldSides::write_ghosts(Particles& p) const {
  for (std::size_t g = 0; g < p.ghost_source.size(); ++g) {
    const int s = free_field_side(p, g, sides_, compliant_base_);
    if (s < 0) continue;
    const FreeFieldSide& side = sides_[s];
    const std::size_t k = p.real + g;
    const Vec2& source = p.position[p.ghost_source[g]];
    const double y = source.y();
    p.position[k] = {2.0 * (side.wall + side.column.displacement_at(y)) - source.x(), y};
    p.velocity[k] = {side.column.velocity_at(y), 0.0};
    // A base ghost moves with the column's base node (below its bottom) and keeps the base's
    // mirrored stress.
    if (p.ghost_source[g] >= p.soil) continue;
    Stress stress = side.static_stress_at(y);
    stress.xy += side.column.dynamic_shear_at(y);
    p.stress[k] = stress;
  }
}

void FreeFieldSides::add_dashpots(Particles& p) {
  std::size_t d = 0;
  for (const FreeFieldSide& side : sides_) {
    for (std::uint32_t i : side.dashpots) {
      const Vec2& v = p.velocity[i];
      const double v_ff = side.column.velocity_at(p.position[i].y());
      const Vec2 a(-dashpot_rate_[d].x() * (v.x() - v_ff), -dashpot_rate_[d].y() * v.y());
      dashpot_acceleration_[d++] = a;
      p.acceleration[i] += a;
    }
  }
}

void FreeFieldSides::measure_ghost_forces(const Particles& p, const NeighbourList& list,
                                          const CubicSplineKernel& kernel) {
  ghost_acceleration_.assign(receivers_.size(), Vec2::Zero());
  for (std::size_t r = 0; r < receivers_.size(); ++r) {
    const std::size_t i = receivers_[r];
    if (i >= p.soil && !compliant_base_) continue;  // a rigid base does not move: no work
    const Eigen::Matrix2d s_i = corrected(p, i, p.stress[i]);
    Vec2 a = Vec2::Zero();
    for_each_ghost_partner(p, list, kernel, i, [&](std::size_t g, const Vec2& xig, double dist) {
      a += volume(p, g) * (s_i + corrected(p, g, p.stress[g])) * kernel.gradient(xig, dist);
    });
    ghost_acceleration_[r] = a / p.density[i];  // the volume-weighted sum over rho_i (forces.h)
  }
}

void FreeFieldSides::add_kick_work(const Particles& p, double dt, double& dashpot_work,
                                   double& stress_work) const {
  auto mean_velocity = [&](std::size_t i) { return p.velocity[i] + 0.5 * dt * p.acceleration[i]; };
  std::size_t d = 0;
  for (const FreeFieldSide& side : sides_)
    for (std::uint32_t i : side.dashpots)
      dashpot_work += p.mass[i] * dt * mean_velocity(i).dot(dashpot_acceleration_[d++]);
  for (std::size_t r = 0; r < receivers_.size(); ++r) {
    const std::size_t i = receivers_[r];
    if (i < p.soil) stress_work += p.mass[i] * dt * mean_velocity(i).dot(ghost_acceleration_[r]);
  }
}

void FreeFieldSides::keep_base_velocities(const Particles& p) {
  base_before_.resize(receivers_.size());
  for (std::size_t r = 0; r < receivers_.size(); ++r)
    base_before_[r] = receivers_[r] >= p.soil ? p.velocity[receivers_[r]] : Vec2::Zero();
}

void FreeFieldSides::add_base_kick_work(const Particles& p, double dt, double& stress_work) const {
  if (!compliant_base_) return;
  for (std::size_t r = 0; r < receivers_.size(); ++r) {
    const std::size_t b = receivers_[r];
    if (b < p.soil) continue;
    const Vec2 mean = 0.5 * (base_before_[r] + p.velocity[b]);  // the column's, over its kick
    stress_work += p.mass[b] * dt * mean.dot(ghost_acceleration_[r]);
  }
}

void FreeFieldSides::keep_stress_before(const Particles& p) {
  stress_before_.resize(receivers_.size());
  for (std::size_t r = 0; r < receivers_.size(); ++r) stress_before_[r] = p.stress[receivers_[r]];
}

double FreeFieldSides::strain_work(const Particles& p, const NeighbourList& list,
                                   const CubicSplineKernel& kernel, double dt) const {
  double work = 0.0;
  for (std::size_t r = 0; r < receivers_.size(); ++r) {
    const std::size_t i = receivers_[r];
    // V_i V_g (v_g - v_i) . T_i g_ig, T_i at mid-step; C_b = I, v_b = 0 on a rigid base and
    // the column's velocity on a compliant one.
    const Stress mid = 0.5 * (stress_before_[r] + p.stress[i]);
    const Eigen::Matrix2d s_i = corrected(p, i, mid);
    const Vec2& v_i = p.velocity[i];
    for_each_ghost_partner(p, list, kernel, i, [&](std::size_t g, const Vec2& xig, double dist) {
      work += volume(p, i) * volume(p, g) *
              (p.velocity[g] - v_i).dot(s_i * kernel.gradient(xig, dist));
    });
  }
  return work * dt;
}

void FreeFieldSides::on_rebuild(const Particles& p, const NeighbourList& list) {
  find_receivers(p, list);
  for (FreeFieldSide& side : sides_)
    if (side.active())
      for (std::size_t j = 0; j < side.listed_displacement.size(); ++j)
        side.listed_displacement[j] = side.column.node_displacement(j);
}

void FreeFieldSides::find_receivers(const Particles& p, const NeighbourList& list) {
  receivers_.clear();
  for (std::uint32_t i = 0; i < p.real; ++i)
    for (std::uint32_t k = list.offsets[i]; k < list.offsets[i + 1]; ++k)
      if (list.indices[k] >= p.real) {
        receivers_.push_back(i);
        break;
      }
}

double FreeFieldSides::ghost_drift() const {
  double largest = 0.0;
  for (const FreeFieldSide& side : sides_)
    for (std::size_t j = 0; j < side.listed_displacement.size(); ++j)
      largest = std::max(largest,
                         std::abs(side.column.node_displacement(j) - side.listed_displacement[j]));
  return 2.0 * largest;
}

ModelDomain FreeFieldSides::moving_domain(const ModelDomain& domain) const {
  ModelDomain moved = domain;
  moved.walls.left -= sides_[0].column.largest_displacement();
  moved.walls.right += sides_[1].column.largest_displacement();
  return moved;
}

double FreeFieldSides::highest_frequency() const {
  return std::max(sides_[0].column.highest_frequency(), sides_[1].column.highest_frequency());
}

std::vector<double> FreeFieldSides::state() const {
  // 0: none; 1: coupled (start); 2: watched (watch), the same layout.
  std::vector<double> s{active_ ? 1.0 : watching_ ? 2.0 : 0.0};
  if (!active_ && !watching_) return s;
  for (const FreeFieldSide& side : sides_) {
    append(s, std::vector<double>(side.dashpots.begin(), side.dashpots.end()));
    append(s, side.profile_y);
    std::vector<double> profile;
    for (const Stress& t : side.profile) profile.insert(profile.end(), {t.xx, t.yy, t.zz, t.xy});
    append(s, profile);
    append(s, side.column.state());
    append(s, side.listed_displacement);
  }
  std::vector<double> parts;
  for (const Vec2& a : ghost_acceleration_) parts.insert(parts.end(), {a.x(), a.y()});
  append(s, parts);
  parts.clear();
  for (const Vec2& a : dashpot_acceleration_) parts.insert(parts.end(), {a.x(), a.y()});
  append(s, parts);
  return s;
}

void FreeFieldSides::restore(const Scenario& scenario, const ModelDomain& domain,
                             const Particles& p, const NeighbourList& list,
                             const std::vector<double>& s) {
  *this = FreeFieldSides();
  if (s.empty() || s[0] == 0.0) return;
  active_ = s[0] == 1.0;
  watching_ = s[0] == 2.0;
  compliant_base_ = scenario.base.type == BaseBoundary::Type::compliant;
  sides_[0].wall = domain.walls.left;
  sides_[1].wall = domain.walls.right;
  std::size_t at = 1;
  for (FreeFieldSide& side : sides_) {
    for (double i : take(s, at)) side.dashpots.push_back(static_cast<std::uint32_t>(i));
    side.profile_y = take(s, at);
    const std::vector<double> profile = take(s, at);
    for (std::size_t k = 0; k + 3 < profile.size(); k += 4)
      side.profile.push_back({profile[k], profile[k + 1], profile[k + 2], profile[k + 3]});
    const std::vector<double> column = take(s, at);
    const std::vector<double> listed = take(s, at);
    if (side.dashpots.empty()) continue;
    build_column(scenario, domain, side, side.profile_y.back() + 0.5 * domain.spacing);
    side.column.restore(column);
    side.listed_displacement = listed;
  }
  auto vectors = [&](std::vector<Vec2>& out) {
    const std::vector<double> flat = take(s, at);
    for (std::size_t k = 0; k + 1 < flat.size(); k += 2) out.emplace_back(flat[k], flat[k + 1]);
  };
  vectors(ghost_acceleration_);
  vectors(dashpot_acceleration_);
  if (watching_) return;  // nothing of the columns reaches the model
  set_dashpot_rates(scenario, p, domain.spacing);
  find_receivers(p, list);
}

void FreeFieldSides::set_dashpot_rates(const Scenario& scenario, const Particles& p,
                                       double spacing) {
  dashpot_rate_.clear();
  for (const FreeFieldSide& side : sides_)
    for (std::uint32_t i : side.dashpots) {
      const Material& m = scenario.materials[p.material[i]];
      dashpot_rate_.emplace_back(p_wave_speed(m) / spacing, shear_wave_speed(m) / spacing);
    }
}

}  // namespace slopesph
