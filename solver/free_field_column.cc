#include "solver/free_field_column.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace slopesph {

double mohr_coulomb_shear_limit(double sxx, double syy, double cohesion, double friction) {
  const double radius = cohesion * std::cos(friction) - 0.5 * (sxx + syy) * std::sin(friction);
  const double half_difference = 0.5 * (sxx - syy);
  return std::sqrt(std::max(0.0, radius * radius - half_difference * half_difference));
}

FreeFieldColumn::FreeFieldColumn(double bottom, double top, std::vector<ColumnCell> cells,
                                 double base_impedance)
    : bottom_(bottom), top_(top), base_impedance_(base_impedance), cells_(std::move(cells)) {
  const std::size_t n = cells_.size();
  dz_ = n > 0 ? (top_ - bottom_) / static_cast<double>(n) : 0.0;
  u_.assign(n + 1, 0.0);
  v_.assign(n + 1, 0.0);
  a_.assign(n + 1, 0.0);
  internal_.assign(n + 1, 0.0);
  tau_.assign(n, 0.0);
  yielded_.assign(n, 0.0);
}

void FreeFieldColumn::kick(double dt) {
  for (std::size_t j = 1; j < v_.size(); ++j) v_[j] += a_[j] * dt;
  // Node 0: at rest on the rigid base; on a compliant one the dashpot balances the lowest cell.
  if (base_impedance_ > 0.0 && !tau_.empty()) v_[0] = tau_[0] / base_impedance_;
}

void FreeFieldColumn::drift(double dt) {
  for (std::size_t j = 0; j < u_.size(); ++j) u_[j] += v_[j] * dt;
  for (std::size_t c = 0; c < cells_.size(); ++c) {
    const ColumnCell& cell = cells_[c];
    const double trial = tau_[c] + cell.shear_modulus * (v_[c + 1] - v_[c]) / dz_ * dt;
    const double limit = yielded_[c] > 0.0 ? cell.residual_limit : cell.peak_limit;
    // The total shear on the cap: a plastic return of the 1D elastic-perfectly-plastic beam.
    const double total = std::clamp(cell.static_shear + trial, -limit, limit);
    if (total != cell.static_shear + trial) yielded_[c] = 1.0;
    tau_[c] = total - cell.static_shear;
  }
}

void FreeFieldColumn::accelerate(double body_x, const RayleighDamping& damping, bool rayleigh,
                                 double dt) {
  const std::size_t n = cells_.size();
  for (std::size_t j = 1; j <= n; ++j) {
    // Node j carries half of each cell beside it; the top node only the cell below (free surface).
    const double above = j < n ? tau_[j] : 0.0;
    const double mass = 0.5 * dz_ * (cells_[j - 1].density + (j < n ? cells_[j].density : 0.0));
    const double internal = (above - tau_[j - 1]) / mass;
    double a = internal + body_x;
    if (rayleigh) a += -damping.alpha * v_[j] + (damping.beta / dt) * (internal - internal_[j]);
    internal_[j] = internal;
    a_[j] = a;
  }
}

double FreeFieldColumn::interpolate_nodes(const std::vector<double>& values, double y) const {
  if (cells_.empty()) return 0.0;
  const double s = std::clamp((y - bottom_) / dz_, 0.0, static_cast<double>(cells_.size()));
  const auto j = std::min(static_cast<std::size_t>(s), cells_.size() - 1);
  const double w = s - static_cast<double>(j);
  return (1.0 - w) * values[j] + w * values[j + 1];
}

double FreeFieldColumn::velocity_at(double y) const { return interpolate_nodes(v_, y); }
double FreeFieldColumn::displacement_at(double y) const { return interpolate_nodes(u_, y); }

double FreeFieldColumn::dynamic_shear_at(double y) const {
  if (cells_.empty()) return 0.0;
  const std::size_t n = cells_.size();
  // Cell centres at bottom + (c + 1/2) dz, and 0 at the free surface (node N).
  const double s = std::clamp((y - bottom_) / dz_ - 0.5, 0.0, static_cast<double>(n) - 0.5);
  const auto c = static_cast<std::size_t>(s);
  const double w = s - static_cast<double>(c);
  const double next = c + 1 < n ? tau_[c + 1] : 0.0;
  const double span = c + 1 < n ? 1.0 : 0.5;  // the last interval ends at the surface
  return tau_[c] + (next - tau_[c]) * std::min(1.0, w / span);
}

double FreeFieldColumn::largest_displacement() const {
  double largest = 0.0;
  for (double u : u_) largest = std::max(largest, std::abs(u));
  return largest;
}

HeightRange FreeFieldColumn::yielded_range() const {
  HeightRange range;
  for (std::size_t c = 0; c < cells_.size(); ++c) {
    if (!(yielded_[c] > 0.0)) continue;
    // A cell built at or past its strength (a static profile straddling a material boundary, or
    // side particles at yield after loading) is clamped at its first step, moved or not: that is
    // the profile's, not the motion's failure.
    if (!(std::abs(cells_[c].static_shear) < cells_[c].peak_limit)) continue;
    const double cell_bottom = bottom_ + static_cast<double>(c) * dz_;
    if (range.empty()) range.bottom = cell_bottom;  // the lowest: top is still NaN
    range.top = cell_bottom + dz_;
  }
  return range;
}

double FreeFieldColumn::highest_frequency() const {
  double fastest = 0.0;
  for (const ColumnCell& c : cells_)
    fastest = std::max(fastest, std::sqrt(c.shear_modulus / c.density));
  return dz_ > 0.0 ? 2.0 * fastest / dz_ : 0.0;
}

std::vector<double> FreeFieldColumn::state() const {
  std::vector<double> s;
  for (const auto* part : {&u_, &v_, &a_, &internal_, &tau_, &yielded_})
    s.insert(s.end(), part->begin(), part->end());
  return s;
}

void FreeFieldColumn::restore(const std::vector<double>& s) {
  const std::size_t n = cells_.size();
  if (s.size() != 4 * (n + 1) + 2 * n)
    throw std::invalid_argument("the snapshot's free-field column is not this scenario's");
  auto next = s.begin();
  for (auto* part : {&u_, &v_, &a_, &internal_, &tau_, &yielded_}) {
    std::copy(next, next + static_cast<long>(part->size()), part->begin());
    next += static_cast<long>(part->size());
  }
}

}  // namespace slopesph
