// Warnings about the model an input builds, known before the first step (summary.h Warning; the
// run's summary and job status carry them with the rest, trust.h): a material zone or a water
// table that places no particle, and parts of the geometry too thin for the particle spacing.
// The input is legal and the run goes on; what it computes may not be what the document meant.
#pragma once

#include <vector>

#include "solver/scenario.h"
#include "solver/summary.h"

namespace slopesph {

// A slope platform (toe, crest) or foundation thinner than this many spacings holds fewer than
// two particles across: one line of particles, all surface, carries no gradient across itself.
constexpr double kThinnestPartSpacings = 2.0;
// A slope face lower than this many smoothing lengths (two kernel supports, 4h = 4.8 dp at the
// default h = 1.2 dp) cannot hold a slip surface with a kernel support of soil above and below
// it: the sliding mass and the ground under it are then each less than one particle's reach.
constexpr double kLowestFaceSmoothingLengths = 4.0;

// Codes: material_zone_empty (a zone that decides the material of no particle: outside the soil,
// above the ground, between lattice points, or covered by later zones), water_table_empty (no
// particle below the line: a line under the soil or at its base) and geometry_under_resolved.
std::vector<Warning> model_warnings(const Scenario& scenario);

}  // namespace slopesph
