// Bearer tokens from --token-file. One token per line: "NAME TOKEN" (NAME owns the jobs that the
// token submits; only NAME is stored, never the token). Blank lines and lines starting with #
// are skipped.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>

namespace slopesph::service {

class TokenTable {
 public:
  TokenTable() = default;  // authentication off
  // Throws std::runtime_error naming the line of a malformed or duplicate entry.
  static TokenTable load(const std::filesystem::path& file);

  bool enabled() const { return !owner_by_token_.empty(); }
  // The owner of the token in an "Authorization: Bearer TOKEN" header; nullopt if not valid.
  std::optional<std::string> owner_of(const std::string& authorization) const;

 private:
  std::map<std::string, std::string> owner_by_token_;
};

// Whether a listen address is on this machine only (127.0.0.0/8, ::1, localhost).
bool is_loopback_host(const std::string& host);

}  // namespace slopesph::service
