// The engineering summary as one flat table of named, unit-suffixed values, and its warnings.
// Both summary.json and the /summary group of result.h5 are written from here, so they carry the
// same numbers and the same warnings.
#pragma once

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "solver/summary.h"

namespace slopesph::results {

struct SummaryField {
  std::string name;  // unit-suffixed, e.g. "crest_displacement_x_m"
  std::variant<double, std::int64_t, bool> value;
  std::string description;
};

std::vector<SummaryField> summary_fields(const Summary& summary);

// The names of summary_fields: a dynamic run's and, with `strength_reduction`, a
// strength-reduction run's (its own values after the others). The columns of a sweep's table.
std::vector<std::string> summary_field_names(bool strength_reduction);

// The value that only a strength-reduction run's summary has: a sweep whose members' summaries
// have it tabulates the strength-reduction values too.
inline constexpr const char* kStrengthReductionFactorName = "strength_reduction_factor_of_safety";

// The warnings are a list, not a value of the table: summary.json's first key (an array of
// objects with these members) and /summary/warnings in result.h5 (one record per warning, a
// string member per entry here).
inline constexpr const char* kWarningsName = "warnings";
struct WarningMember {
  const char* name;
  std::string Warning::*member;
};
inline constexpr WarningMember kWarningMembers[] = {{"code", &Warning::code},
                                                    {"message", &Warning::message}};

// Polylines are lists of points, not values of the table: summary.json's last keys (an array of
// [x, y] pairs, in metres rounded to kPolylineResolution) and datasets of /summary in result.h5
// (N x 2, full precision, units "m"; 0 x 2 when the polyline is empty).
struct SummaryPolyline {
  const char* json_name;     // unit-suffixed, e.g. "slip_surface_m"
  const char* dataset_name;  // its dataset in /summary, e.g. "slip_surface"
  std::vector<Vec2> Summary::*member;
};
inline constexpr SummaryPolyline kSummaryPolylines[] = {
    {"slip_surface_m", "slip_surface", &Summary::slip_surface}};
// A strength-reduction run's trials (Summary::strength_reduction), in the order run: summary.json's
// last key, an array of {factor, outcome, hold_displacement_m, crest_displacement_m,
// max_plastic_strain, steps}, and the group /summary/strength_reduction_trials of result.h5, one
// dataset per member (outcome as text records). Absent from a dynamic run's summary.
inline constexpr const char* kStrengthTrialsName = "strength_reduction_trials";
inline constexpr double kPolylineResolution = 1e-3;  // m: summary.json rounds to the millimetre
// summary.json's numbers keep this many significant digits (result.h5 keeps them all): more
// than the method resolves, and no 16-digit floats for a reader to wonder about.
inline constexpr int kSummarySignificantDigits = 6;

}  // namespace slopesph::results
