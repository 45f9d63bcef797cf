#include "stability/bishop.h"

#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace slopesph::stability {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Per slice, what the method's sums need, with alpha, the inclination of the slice's base chord,
// measured so that positive alpha drives the mass; s = +1 when the weight turns the mass towards
// -x at its base (the slope faces -x), -1 when it faces +x. The weight's moment arm is its
// horizontal distance to the centre, s (x - xc), which for a base on the circle is R sin(alpha).
struct SliceTerms {
  double weight;          // N/m, W
  double sin_alpha;       // -
  double cos_alpha;       // -
  double weight_lever;    // s (x - xc) / R, -
  double seismic_lever;   // d / R, -
  double cohesive_force;  // N/m, c b
  double pore_force;      // N/m, u b
};

// The slice's weight (N/m) and the height of its centre of mass (m): dry or moist above the
// water table, saturated below it.
std::pair<double, double> weight_of(const Slice& slice, const Strength& strength) {
  const double dry_area = slice.area - slice.submerged_area;
  const double dry = strength.unit_weight * dry_area;
  const double wet = strength.saturated_unit_weight * slice.submerged_area;
  if (!(slice.submerged_area > 0.0)) return {dry, slice.centroid_y};
  const double dry_centroid =
      dry_area > 0.0 ? (slice.area * slice.centroid_y -
                        slice.submerged_area * slice.submerged_centroid_y) / dry_area
                     : 0.0;
  return {dry + wet, (dry * dry_centroid + wet * slice.submerged_centroid_y) / (dry + wet)};
}

std::vector<SliceTerms> slice_terms(const SlipMass& mass, const SlipCircle& circle,
                                    const Strength& strength) {
  double weight_moment = 0.0;
  for (const Slice& slice : mass.slices) weight_moment += slice.area * (slice.x - circle.centre.x());
  const double sense = weight_moment >= 0.0 ? 1.0 : -1.0;
  std::vector<SliceTerms> terms;
  terms.reserve(mass.slices.size());
  const double r = circle.radius;
  for (const Slice& slice : mass.slices) {
    const double secant = std::sqrt(1.0 + slice.base_slope * slice.base_slope);
    const auto [weight, centre_y] = weight_of(slice, strength);
    terms.push_back({weight, sense * slice.base_slope / secant, 1.0 / secant,
                     sense * (slice.x - circle.centre.x()) / r, (circle.centre.y() - centre_y) / r,
                     strength.cohesion * slice.width,
                     strength.water_unit_weight * slice.base_head * slice.width});
  }
  return terms;
}

// sum[(c b + (W - u b) tan(phi)) / m_alpha(F)]; infinity when the m_alpha guard rejects the
// circle.
double resisting_sum(const std::vector<SliceTerms>& terms, double tan_phi, double f) {
  double sum = 0.0;
  for (const SliceTerms& t : terms) {
    const double m_alpha = t.cos_alpha + t.sin_alpha * tan_phi / f;
    if (t.sin_alpha < 0.0 && m_alpha < kMinimumMAlpha) return kInfinity;
    sum += (t.cohesive_force + (t.weight - t.pore_force) * tan_phi) / m_alpha;
  }
  return sum;
}

}  // namespace

double bishop_factor_of_safety(const SlipMass& mass, const SlipCircle& circle,
                               const Strength& strength, double kh) {
  const std::vector<SliceTerms> terms = slice_terms(mass, circle, strength);
  double driving = 0.0;
  for (const SliceTerms& t : terms) driving += t.weight * (t.weight_lever + kh * t.seismic_lever);
  if (!(driving > 0.0)) return kInfinity;
  // Start from F = 1; the map F -> sum / driving is flat (its slope is about tan(phi)/F times a
  // small ratio), so it converges in a handful of iterations.
  double f = 1.0;
  for (int iteration = 0; iteration < 200; ++iteration) {
    const double next = resisting_sum(terms, strength.tan_phi, f) / driving;
    if (!std::isfinite(next) || next <= 0.0) return kInfinity;
    const bool converged = std::abs(next - f) <= 1e-9 * next;
    f = next;
    if (converged) return f;
  }
  return f;  // the iteration contracts (dF_next/dF < 1); 200 steps are never reached in practice
}

double bishop_yield_coefficient(const SlipMass& mass, const SlipCircle& circle,
                                const Strength& strength) {
  const std::vector<SliceTerms> terms = slice_terms(mass, circle, strength);
  double gravity = 0.0, seismic = 0.0;
  for (const SliceTerms& t : terms) {
    gravity += t.weight * t.weight_lever;
    seismic += t.weight * t.seismic_lever;
  }
  if (!(gravity > 0.0) || !(seismic > 0.0)) return kInfinity;
  return (resisting_sum(terms, strength.tan_phi, 1.0) - gravity) / seismic;
}

}  // namespace slopesph::stability
