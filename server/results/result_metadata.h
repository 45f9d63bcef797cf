// The /metadata group of result.h5: format and code version, the scenario, the units convention
// and the model choices, so a result file explains itself without the code that wrote it.
#pragma once

#include <hdf5.h>

#include <string>

#include "solver/scenario.h"

namespace slopesph::results {

// Version of the layout documented in docs/results-format.md. Minor: additions only; major:
// anything a reader of the previous version would misread.
inline constexpr const char* kFormatVersion = "1.6";

// The git commit the code was built from.
const char* code_version();

// Writes the attributes of /metadata into `group`. Caller holds hdf5_mutex().
void write_metadata(hid_t group, const Scenario& scenario, const std::string& scenario_json);

}  // namespace slopesph::results
