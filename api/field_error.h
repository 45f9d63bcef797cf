// One problem found in a scenario document, located by a JSON Pointer.
#pragma once

#include <string>

namespace slopesph::api {

struct FieldError {
  std::string pointer;  // RFC 6901, e.g. "/material/poisson_ratio"; "" for the whole document
  std::string message;  // one human sentence, e.g. "must be in (0, 0.5), got 0.6"
};

}  // namespace slopesph::api
