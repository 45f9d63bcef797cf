#include "server/cli/closed_form_input.h"

#include <cstdio>
#include <iostream>
#include <limits>

#include <nlohmann/json.hpp>

#include "api/document_file.h"

namespace slopesph::cli {

std::optional<api::ParsedScenario> read_closed_form_scenario(const std::string& command,
                                                             const std::string& path) {
  const api::DocumentFile file = api::read_document_file(path);
  if (!file.error.empty()) {
    std::fprintf(stderr, "slopesph %s: %s\n", command.c_str(), file.error.c_str());
    return std::nullopt;
  }
  const api::Limits unlimited{std::numeric_limits<long>::max(), std::numeric_limits<long>::max()};
  api::ParsedScenario parsed = api::parse_scenario(file.document, unlimited);
  if (!parsed.errors.empty()) {
    std::cout << nlohmann::json{{"errors", api::errors_to_json(parsed.errors)}}.dump(
                     2, ' ', false, nlohmann::json::error_handler_t::replace)
              << '\n';
    return std::nullopt;
  }
  return parsed;
}

}  // namespace slopesph::cli
