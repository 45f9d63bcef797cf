// Files that appear complete or not at all: write to `<name>.tmp`, fsync, rename, fsync the folder.
#pragma once

#include <filesystem>
#include <string>

namespace slopesph::results {

// Name under which `final_path` is written before it is complete.
std::filesystem::path temporary_path(const std::filesystem::path& final_path);

// fsyncs `from`, renames it to `to` (replacing it) and fsyncs the folder so the rename is durable.
// Throws std::runtime_error.
void commit_file(const std::filesystem::path& from, const std::filesystem::path& to);

// Writes `text` to `final_path` through a temporary file. Throws std::runtime_error.
void write_text_file_atomically(const std::filesystem::path& final_path, const std::string& text);

// Removes a file if it exists; never throws (used on failure paths).
void remove_quietly(const std::filesystem::path& path) noexcept;

}  // namespace slopesph::results
