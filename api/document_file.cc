#include "api/document_file.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "api/json_text.h"

namespace slopesph::api {

DocumentFile read_document_file(const std::string& path) {
  DocumentFile file;
  std::error_code ignored;
  if (std::filesystem::is_directory(path, ignored)) {
    file.error = "cannot read '" + path + "': it is a directory";
    return file;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    file.error = "cannot open '" + path + "': " + std::strerror(errno);
    return file;
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) {
    file.error = "cannot read '" + path + "': " + std::strerror(errno);
    return file;
  }
  ParsedText parsed = parse_json_text(text.str());
  if (!parsed.document) {
    file.error = "'" + path + "' is not JSON: " + parsed.error;
    file.document = nullptr;
  } else {
    file.document = std::move(*parsed.document);
  }
  return file;
}

}  // namespace slopesph::api
