#include "stability/slice_terms.h"

#include <cmath>

namespace slopesph::stability {

std::vector<SliceTerms> slice_terms(const SlipMass& mass, const SlipCircle& circle,
                                    const Strength& strength) {
  double weight_moment = 0.0;
  for (const Slice& slice : mass.slices)
    weight_moment += slice.area * (slice.x - circle.centre.x());
  const double sense = weight_moment >= 0.0 ? 1.0 : -1.0;
  std::vector<SliceTerms> terms;
  terms.reserve(mass.slices.size());
  const double r = circle.radius;
  for (const Slice& slice : mass.slices) {
    const double secant = std::sqrt(1.0 + slice.base_slope * slice.base_slope);
    terms.push_back({strength.unit_weight * slice.area, sense * slice.base_slope / secant,
                     1.0 / secant, sense * (slice.x - circle.centre.x()) / r,
                     (circle.centre.y() - slice.centroid_y) / r, strength.cohesion * slice.width});
  }
  return terms;
}

}  // namespace slopesph::stability
