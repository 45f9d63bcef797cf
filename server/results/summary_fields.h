// The engineering summary as one flat table of named, unit-suffixed values. Both summary.json and
// the /summary attributes of result.h5 are written from it, so they carry the same numbers.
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

}  // namespace slopesph::results
