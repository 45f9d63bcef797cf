// Small helpers shared by the scenario contract tests.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/scenario_json.h"

namespace slopesph::api::testing {

// The pointers of every error, in the order reported.
std::vector<std::string> pointers(const ParsedScenario& parsed);

// The message of the error at `pointer`, or "" when there is none (the first when several).
std::string message_at(const ParsedScenario& parsed, const std::string& pointer);

// A printable list of the errors, for assertion messages.
std::string describe(const ParsedScenario& parsed);

}  // namespace slopesph::api::testing
