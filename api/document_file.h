// Reading a scenario document from disk, for the command line: a missing file or text that is not
// JSON becomes one human sentence instead of an exception.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace slopesph::api {

struct DocumentFile {
  nlohmann::json document;  // null when error is set
  std::string error;        // one line, e.g. "cannot open 'x.json': No such file or directory"
};

DocumentFile read_document_file(const std::string& path);

}  // namespace slopesph::api
