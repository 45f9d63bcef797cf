// Builds the engineering summary (solver/summary.h) from the final particle state.
#pragma once

#include <cstddef>
#include <vector>

#include "solver/domain.h"
#include "solver/particles.h"
#include "solver/summary.h"

namespace slopesph {

// Plastic shear strain above which a particle counts as part of a shear band.
constexpr double kShearBandStrain = 0.05;
// The plastic shear strains whose exceedance the summary counts (Summary::sheared_1pct, _10pct).
constexpr double kShearedStrainLow = 0.01;
constexpr double kShearedStrainHigh = 0.10;
// Width of the slices along a band whose centroids make the slip surface polyline, in spacings:
// wide enough that each slice spans the band, narrow enough to follow its curvature.
constexpr double kSlipSliceSpacings = 1.5;

// `start` holds the soil positions at the start of shaking, `smoothing_length` is h in m.
Summary summarize(const Particles& particles, const Scenario& scenario,
                  const std::vector<Vec2>& start, double smoothing_length);

// The particles where a band can come out of the soil: free-surface particles (fewer than the 8
// lattice neighbours of an interior particle, not merely cut by the base or a side wall) and the
// particles of the side columns (domain.h on_side_column), where a band runs into a wall.
std::vector<bool> band_exits(const std::vector<Vec2>& start, const ModelDomain& domain);

// The particles (indices into `start`, ascending) of the connected band of sheared particles
// (plastic strain at least kShearBandStrain, lattice neighbours within 1.5 spacings at the start
// of shaking) that reaches `exits` at two points at least a quarter of the model width apart: a
// slip surface that crosses the slope. Of several, the one whose exits lie farthest apart; empty
// when none does.
std::vector<std::size_t> slip_band(const std::vector<Vec2>& start,
                                   const std::vector<double>& plastic_strain,
                                   const std::vector<bool>& exits, double spacing,
                                   double model_width);

// True when slip_band finds a band.
bool slip_surface_formed(const std::vector<Vec2>& start, const std::vector<double>& plastic_strain,
                         const std::vector<bool>& exits, double spacing, double model_width);

// The slip surface along `band` (from slip_band), in m at the start of shaking. Its two exits are
// the groups of connected exit particles that hold the band's exit particles of lowest and of
// highest x. Each band particle gets its position along the band, half the difference of its
// distances through the band (shortest lattice paths) from the two exits; the band is cut into
// slices kSlipSliceSpacings wide in that position, and each slice gives its centroid weighted by
// plastic strain. The polyline runs from the exit of lower x through the slices to the other
// exit, each exit the point of `outline` nearest to the weighted centroid of its particles in the
// end slice (a band that runs up a wall comes out at the top of that stretch): it follows a band
// of any shape (the steep back scarp behind a crest too, which slices in x would not).
// Empty when `band` is.
std::vector<Vec2> slip_surface_polyline(const std::vector<Vec2>& start,
                                        const std::vector<double>& plastic_strain,
                                        const std::vector<std::size_t>& band,
                                        const std::vector<bool>& exits, const Polygon& outline,
                                        double spacing);

// m, the smallest distance from `polyline` to a side wall; NaN for an empty polyline.
double wall_clearance(const std::vector<Vec2>& polyline, const SideWalls& walls);

}  // namespace slopesph
