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

}  // namespace slopesph::results
