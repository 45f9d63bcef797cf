#include "server/results/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace slopesph::results {
namespace {

[[noreturn]] void throw_errno(const std::string& what, const std::filesystem::path& path) {
  throw std::runtime_error(what + " " + path.string() + ": " + std::strerror(errno));
}

void fsync_path(const std::filesystem::path& path, int flags) {
  const int fd = ::open(path.c_str(), flags | O_CLOEXEC);
  if (fd < 0) throw_errno("cannot open", path);
  const int status = ::fsync(fd);
  ::close(fd);
  if (status != 0) throw_errno("cannot fsync", path);
}

}  // namespace

std::filesystem::path temporary_path(const std::filesystem::path& final_path) {
  std::filesystem::path path = final_path;
  path += ".tmp";
  return path;
}

void commit_file(const std::filesystem::path& from, const std::filesystem::path& to) {
  fsync_path(from, O_RDONLY);
  if (::rename(from.c_str(), to.c_str()) != 0) throw_errno("cannot rename to", to);
  const std::filesystem::path folder = to.has_parent_path() ? to.parent_path() : ".";
  fsync_path(folder, O_RDONLY | O_DIRECTORY);
}

void write_text_file_atomically(const std::filesystem::path& final_path, const std::string& text) {
  const std::filesystem::path temporary = temporary_path(final_path);
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) {
      remove_quietly(temporary);
      throw std::runtime_error("cannot write " + temporary.string());
    }
  }
  try {
    commit_file(temporary, final_path);
  } catch (...) {
    remove_quietly(temporary);
    throw;
  }
}

void remove_quietly(const std::filesystem::path& path) noexcept {
  std::error_code ignored;
  std::filesystem::remove(path, ignored);
}

}  // namespace slopesph::results
