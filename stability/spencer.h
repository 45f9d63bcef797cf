// Spencer's method of slices (Spencer 1967, "A method of analysis of the stability of embankments
// assuming parallel inter-slice forces", Geotechnique 17(1), 11-26; Duncan & Wright 2014, ch. 6,
// Spencer's procedure): the interslice forces of every slice boundary lean at one angle theta,
// and the factor of safety F and theta satisfy force equilibrium of every slice and moment
// equilibrium of the whole mass. No tension crack; strength c' + (sigma - u) tan(phi') in
// effective stress, u the pore pressure of a water table at the slice's base (zero in dry ground,
// as bishop.h); the pseudo-static force kh W at each slice's centre of mass, towards the face.
//
// In the frame of slice_terms.h (alpha positive where the base drives the mass), with Q the net
// interslice force on a slice (the push of its neighbour towards the toe less that of its
// neighbour towards the crest), taken at theta above the horizontal and positive up the slope:
// equilibrium normal and parallel to the base, with S = (c l + (N - u l) tan(phi)) / F, gives
//   Q = [W sin(a) + kh W cos(a) - (c l + (W cos(a) - kh W sin(a) - u l) tan(phi)) / F]
//       / [cos(a - theta) + sin(a - theta) tan(phi) / F],
//   N = W cos(a) - kh W sin(a) + Q sin(a - theta).
// No end forces, so force equilibrium of the mass is  sum Q = 0  (the side forces are parallel:
// one equation for both directions), and moment equilibrium about the centre, the normal forces
// passing through it, is  sum S R = sum W (s (x - xc) + kh d)  (the same moment balance as
// bishop.h; at theta = 0 its F is Bishop's). With phi = 0, S = c l / F whatever theta, so F is
// fixed by moments alone: c L R / sum W (s (x - xc) + kh d), Bishop's too.
#pragma once

#include <string>

#include "stability/slice_terms.h"

namespace slopesph::stability {

struct SpencerSolution {
  bool converged = false;
  double factor_of_safety = 0.0;     // F (1 for the yield coefficient)
  double seismic_coefficient = 0.0;  // kh: the given one, or the yield coefficient found
  double interslice_angle = 0.0;     // rad, theta; positive: the crest side pushes down the slope
  int iterations = 0;
  std::string failure;  // why there is no solution; empty when converged
};

// The limit on |theta| and the m_alpha guard: a solution outside them is no solution. The guard
// is Bishop's (bishop.h: kMinimumMAlpha, Whitman & Bailey 1967) with alpha - theta for alpha, as
// Spencer's Q divides by m_alpha(alpha - theta); a denominator <= 0 anywhere is singular.
constexpr double kMaximumSideForceAngle = 1.3962634015954636;  // rad, 80 degrees

// F and theta on this mass at kh, by Newton's method on the two equilibrium residuals from
// (Bishop's F, theta = 0), to |residual| <= 1e-12 of the mass's weight (F to about 1e-11).
// Where that fails and `scan`: the force residual at the moment-equilibrium F is scanned over
// theta in 2-degree steps, a sign change bisected and polished by Newton; with none, there is no
// solution (on steep cohesive slopes the parallel side forces may balance no theta: docs/
// validation.md, "Spencer's method"), and the failure says how near it came. Searches over
// circles leave `scan` off, for speed: a circle that needs it counts as without a solution.
SpencerSolution spencer_factor_of_safety(const SlipMass& mass, const SlipCircle& circle,
                                         const Strength& strength, double kh, bool scan = true);

// The kh at which Spencer's F is 1 (and theta there): the same equations at F = 1 with kh the
// unknown, from (Bishop's k_y, theta = 0). Not converged where the horizontal force does not
// drive the mass.
SpencerSolution spencer_yield_coefficient(const SlipMass& mass, const SlipCircle& circle,
                                          const Strength& strength, bool scan = true);

}  // namespace slopesph::stability
