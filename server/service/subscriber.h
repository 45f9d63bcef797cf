// The execute request's `subscriber` block, checked strictly: its errors are JSON Pointers under
// /subscriber, in the same 422 problem as the scenario's.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/field_error.h"
#include "server/service/callback.h"

namespace slopesph::service {

inline constexpr std::size_t kMinSecretLength = 16, kMaxSecretLength = 256;

struct ParsedSubscriber {
  std::optional<Subscriber> subscriber;  // when the block is valid (link_base left empty)
  std::vector<api::FieldError> errors;
};

// `block` is the value of the request's "subscriber" key.
ParsedSubscriber parse_subscriber(const nlohmann::json& block);

// An absolute http:// URI split for the HTTP client: host, port and the request target (path
// and query, "/" when the URI has none). The host of an [IPv6] address is the address without
// brackets: cpp-httplib 0.11.4's Client("http://[...]") reads only digits and colons between
// them, so http://[fd00::1a]:8080 would never connect; Client(host, port) takes any address.
struct HttpUri {
  std::string host;
  int port = 80;
  std::string target;
};
// nullopt, with the reason in `why`, for anything but an absolute http:// URI with a host and
// no user information, fragment, blanks or control characters.
std::optional<HttpUri> split_http_uri(const std::string& uri, std::string* why = nullptr);

}  // namespace slopesph::service
