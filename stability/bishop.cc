#include "stability/bishop.h"

#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "stability/slice_terms.h"

namespace slopesph::stability {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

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
