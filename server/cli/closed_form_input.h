// The scenario of a closed-form command (`slopesph stability`, `slopesph newmark`): read and
// validated without the particle and step budgets, since these answers never build the particle
// model. A file that cannot be read is one line on stderr; an invalid scenario is its errors as
// JSON on stdout ({"errors": [...]}), as the commands' other answers are JSON.
#pragma once

#include <optional>
#include <string>

#include "api/scenario_json.h"

namespace slopesph::cli {

// nullopt after saying why (the command then exits kExitUsage).
std::optional<api::ParsedScenario> read_closed_form_scenario(const std::string& command,
                                                             const std::string& path);

}  // namespace slopesph::cli
