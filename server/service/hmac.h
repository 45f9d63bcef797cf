// HMAC-SHA256 (RFC 2104 with FIPS 180-4 SHA-256), through OpenSSL's libcrypto.
#pragma once

#include <string>
#include <string_view>

namespace slopesph::service {

// The MAC of `message` under `key`, as 64 lower-case hex digits.
std::string hmac_sha256_hex(std::string_view key, std::string_view message);

}  // namespace slopesph::service
