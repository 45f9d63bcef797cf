#include "server/service/auth.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace slopesph::service {

TokenTable TokenTable::load(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read the token file " + file.string());
  TokenTable table;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    std::istringstream fields(line);
    std::string owner, token, extra;
    if (!(fields >> owner) || owner.front() == '#') continue;
    const std::string where = file.string() + ":" + std::to_string(number);
    if (!(fields >> token) || (fields >> extra)) {
      throw std::runtime_error(where + ": expected 'NAME TOKEN'");
    }
    if (token.size() < 16)
      throw std::runtime_error(where + ": a token needs 16 characters or more");
    if (!table.owner_by_token_.emplace(token, owner).second) {
      throw std::runtime_error(where + ": this token is listed twice");
    }
  }
  if (!table.enabled()) throw std::runtime_error(file.string() + " lists no token");
  return table;
}

std::optional<std::string> TokenTable::owner_of(const std::string& authorization) const {
  const std::string scheme = "Bearer ";
  if (authorization.compare(0, scheme.size(), scheme) != 0) return std::nullopt;
  const auto found = owner_by_token_.find(authorization.substr(scheme.size()));
  if (found == owner_by_token_.end()) return std::nullopt;
  return found->second;
}

bool is_loopback_host(const std::string& host) {
  return host == "localhost" || host == "::1" || host.rfind("127.", 0) == 0;
}

}  // namespace slopesph::service
