// One problem found in a scenario document, located by a JSON Pointer.
#pragma once

#include <cstddef>
#include <sstream>
#include <string>
#include <vector>

namespace slopesph::api {

struct FieldError {
  std::string pointer;  // RFC 6901, e.g. "/material/poisson_ratio"; "" for the whole document
  std::string message;  // one human sentence, e.g. "must be in (0, 0.5), got 0.6"
  // > 0 only on the last entry of a capped list: how many problems it stands for, unlisted.
  std::size_t unlisted = 0;
};

// How many problems a list reports: one per entry, and the unlisted ones of a capped list.
inline std::size_t problem_count(const std::vector<FieldError>& errors) {
  std::size_t count = 0;
  for (const FieldError& error : errors) count += error.unlisted > 0 ? error.unlisted : 1;
  return count;
}

// A number as the error messages write it (the stream's default: 6 significant digits).
inline std::string format_number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

}  // namespace slopesph::api
