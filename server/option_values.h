// Parsing of numeric command-line option values, shared by every `slopesph` subcommand, so that a
// bad value reads the same everywhere and is never half-accepted ("12abc" is refused).
#pragma once

#include <stdexcept>
#include <string>

namespace slopesph::cli {

// The whole of `text` as an integer in [low, high]; otherwise std::invalid_argument naming
// `option`.
inline long integer_option(const std::string& option, const std::string& text, long low,
                           long high) {
  std::size_t used = 0;
  long value = 0;
  try {
    value = std::stol(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (text.empty() || used != text.size() || value < low || value > high) {
    throw std::invalid_argument(option + " needs an integer in [" + std::to_string(low) + ", " +
                                std::to_string(high) + "], got '" + text + "'");
  }
  return value;
}

}  // namespace slopesph::cli
