#include "stability/slice_terms.h"

#include <cmath>
#include <utility>

namespace slopesph::stability {

namespace {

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

}  // namespace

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
    const auto [weight, centre_y] = weight_of(slice, strength);
    terms.push_back({weight, sense * slice.base_slope / secant, 1.0 / secant,
                     sense * (slice.x - circle.centre.x()) / r, (circle.centre.y() - centre_y) / r,
                     strength.cohesion * slice.width,
                     strength.water_unit_weight * slice.base_head * slice.width});
  }
  return terms;
}

}  // namespace slopesph::stability
