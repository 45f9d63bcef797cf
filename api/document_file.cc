#include "api/document_file.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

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
  try {
    file.document = nlohmann::json::parse(text.str());
  } catch (const nlohmann::json::parse_error& error) {
    // e.what() reads "[json.exception.parse_error.101] parse error at line 3, column 5: ...".
    std::string detail = error.what();
    const std::size_t start = detail.find("] ");
    if (start != std::string::npos) detail = detail.substr(start + 2);
    file.error = "'" + path + "' is not JSON: " + detail;
    file.document = nullptr;
  }
  return file;
}

}  // namespace slopesph::api
