// What the methods of slices (bishop.h, spencer.h) need of each slice of a slip mass on a circle,
// in one frame, with the weight dry or moist above a water table and saturated below it: alpha, the inclination of the slice's base chord, is measured so that positive
// alpha drives the mass (Duncan & Wright 2014, sec. 6.8), whichever way the slope faces.
#pragma once

#include <vector>

#include "stability/slip_circle.h"

namespace slopesph::stability {

struct Strength {
  double cohesion;     // Pa
  double tan_phi;      // -
  double unit_weight;  // N/m^3, rho g (above the water table)
  // Only where a slice lies below a water table (Slice::submerged_area, base_head):
  double saturated_unit_weight = 0.0;  // N/m^3, rho_sat g
  double water_unit_weight = 0.0;      // N/m^3, rho_w g
};

// s = +1 when the weight turns the mass towards -x at its base (the slope faces -x), -1 when it
// faces +x. The weight's moment arm is its horizontal distance to the centre, s (x - xc), which
// for a base on the circle is R sin(alpha).
struct SliceTerms {
  double weight;          // N/m, W
  double sin_alpha;       // -
  double cos_alpha;       // -
  double weight_lever;    // s (x - xc) / R, -
  double seismic_lever;   // d / R, -: d the height of the centre above the slice's centre of mass
  double cohesive_force;  // N/m, c b (c l = c b / cos(alpha) along the base)
  double pore_force;      // N/m, u b (u l = u b / cos(alpha) along the base)
};

std::vector<SliceTerms> slice_terms(const SlipMass& mass, const SlipCircle& circle,
                                    const Strength& strength);

}  // namespace slopesph::stability
