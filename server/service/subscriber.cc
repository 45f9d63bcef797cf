#include "server/service/subscriber.h"

#include <algorithm>
#include <array>
#include <regex>

#include "api/field_spec.h"  // pointer_token

namespace slopesph::service {
namespace {

constexpr std::size_t kMaxUriLength = 2048;  // what browsers and proxies commonly accept

struct UriField {
  const char* key;
  std::optional<std::string> Subscriber::*member;
};
constexpr std::array<UriField, 3> kUriFields = {{{"successUri", &Subscriber::success_uri},
                                                 {"failedUri", &Subscriber::failed_uri},
                                                 {"inProgressUri", &Subscriber::in_progress_uri}}};

bool is_uri_field(const std::string& key) {
  return std::any_of(kUriFields.begin(), kUriFields.end(),
                     [&](const UriField& field) { return key == field.key; });
}

bool printable_ascii(const std::string& text) {
  return std::all_of(text.begin(), text.end(),
                     [](unsigned char c) { return c >= 0x21 && c <= 0x7e; });
}

std::optional<std::string> uri_at(const nlohmann::json& block, const char* key,
                                  std::vector<api::FieldError>& errors) {
  if (!block.contains(key)) return std::nullopt;
  const std::string pointer = std::string("/subscriber/") + key;
  const nlohmann::json& value = block.at(key);
  if (!value.is_string()) {
    errors.push_back({pointer, "must be a string, an absolute http:// URI"});
    return std::nullopt;
  }
  const std::string uri = value.get<std::string>();
  std::string why;
  if (!split_http_uri(uri, &why)) {
    errors.push_back({pointer, why});
    return std::nullopt;
  }
  return uri;
}

void check_secret(const nlohmann::json& block, Subscriber& subscriber,
                  std::vector<api::FieldError>& errors) {
  const std::string range = std::to_string(kMinSecretLength) + " to " +
                            std::to_string(kMaxSecretLength) + " printable ASCII characters";
  if (!block.contains("secret")) {
    errors.push_back({"/subscriber/secret",
                      "required: the key of the callbacks' HMAC-SHA256 "
                      "signature, " +
                          range});
    return;
  }
  const nlohmann::json& value = block.at("secret");
  const std::string secret = value.is_string() ? value.get<std::string>() : "";
  // The length is told, the secret itself never: error messages are logged and returned.
  if (!value.is_string() || secret.size() < kMinSecretLength || secret.size() > kMaxSecretLength ||
      !printable_ascii(secret)) {
    errors.push_back({"/subscriber/secret", "must be " + range});
    return;
  }
  subscriber.secret = secret;
}

// HOST[:PORT] read into `uri`'s host (an [IPv6] address without its brackets) and port, or why
// it cannot be connected to: a DNS name or IPv4 address, or an [IPv6] address, and a port of 1
// to 65535 when one is given (80 when none is).
std::string read_authority(const std::string& authority, HttpUri& uri) {
  static const std::regex form(R"(([A-Za-z0-9.-]+|\[([0-9A-Fa-f:.]+)\])(:([0-9]{1,5}))?)");
  std::smatch part;
  if (!std::regex_match(authority, part, form)) {
    return "must name a host as HOST or HOST:PORT (a DNS name, an IPv4 address or an [IPv6] "
           "address), got '" + authority.substr(0, 80) + "'";
  }
  uri.host = part[2].matched ? part[2].str() : part[1].str();
  if (part[3].matched) {
    uri.port = part[4].length() > 0 ? std::stoi(part[4].str()) : 0;
    if (uri.port < 1 || uri.port > 65535) return "must have a port of 1 to 65535";
  }
  return "";
}

}  // namespace

std::optional<HttpUri> split_http_uri(const std::string& uri, std::string* why) {
  const auto refuse = [why](const std::string& reason) {
    if (why) *why = reason;
    return std::nullopt;
  };
  if (uri.size() > kMaxUriLength) {
    return refuse("longer than " + std::to_string(kMaxUriLength) + " characters");
  }
  if (uri.rfind("https://", 0) == 0) {
    return refuse(
        "https is not supported: this server has no TLS client; give an http:// URI "
        "(behind a TLS proxy, say)");
  }
  const std::string scheme = "http://";
  if (uri.rfind(scheme, 0) != 0) return refuse("must be an absolute http:// URI");
  if (!printable_ascii(uri)) return refuse("must not contain blanks or control characters");
  if (uri.find('#') != std::string::npos) return refuse("must not have a fragment (#...)");
  const std::size_t target_at = uri.find_first_of("/?", scheme.size());
  const std::string authority = uri.substr(scheme.size(), target_at - scheme.size());
  if (authority.empty()) return refuse("must name a host: http://HOST[:PORT]/PATH");
  if (authority.find('@') != std::string::npos) {
    return refuse("must not carry user information (user@host): sign with the secret instead");
  }
  HttpUri split;
  if (const std::string bad = read_authority(authority, split); !bad.empty()) return refuse(bad);
  split.target = target_at == std::string::npos ? "/" : uri.substr(target_at);
  if (split.target.front() == '?') split.target = "/" + split.target;
  return split;
}

ParsedSubscriber parse_subscriber(const nlohmann::json& block) {
  ParsedSubscriber parsed;
  if (!block.is_object()) {
    parsed.errors.push_back({"/subscriber",
                             "must be an object: successUri, failedUri, "
                             "inProgressUri (at least one) and secret"});
    return parsed;
  }
  for (const auto& [key, value] : block.items()) {
    if (!is_uri_field(key) && key != "secret") {
      parsed.errors.push_back({"/subscriber/" + api::spec::pointer_token(key),
                               "unknown key: the subscriber has "
                               "successUri, failedUri, inProgressUri, "
                               "secret"});
    }
  }
  Subscriber subscriber;
  bool any_uri = false;
  for (const UriField& field : kUriFields) {
    any_uri = any_uri || block.contains(field.key);
    subscriber.*field.member = uri_at(block, field.key, parsed.errors);
  }
  if (!any_uri) {
    parsed.errors.push_back(
        {"/subscriber", "needs at least one of successUri, failedUri, inProgressUri"});
  }
  check_secret(block, subscriber, parsed.errors);
  if (parsed.errors.empty()) parsed.subscriber = std::move(subscriber);
  return parsed;
}

}  // namespace slopesph::service
