#include "server/service/byte_range.h"

#include <cctype>
#include <optional>

namespace slopesph::service {
namespace {

std::optional<std::uint64_t> parse_digits(const std::string& text) {
  if (text.empty() || text.size() > 19) return std::nullopt;  // 19 digits fit in 64 bits
  std::uint64_t value = 0;
  for (const char c : text) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return std::nullopt;
    value = value * 10 + static_cast<std::uint64_t>(c - '0');
  }
  return value;
}

}  // namespace

ByteRange parse_byte_range(const std::string& header, std::uint64_t size) {
  const std::string unit = "bytes=";
  ByteRange whole;
  if (header.compare(0, unit.size(), unit) != 0) return whole;
  const std::string spec = header.substr(unit.size());
  if (spec.find(',') != std::string::npos) return whole;  // several ranges: send everything
  const auto dash = spec.find('-');
  if (dash == std::string::npos) return whole;
  const std::string first_text = spec.substr(0, dash);
  const std::string last_text = spec.substr(dash + 1);

  ByteRange range{ByteRange::Kind::partial};
  if (first_text.empty()) {  // suffix range: the last N bytes
    const auto suffix = parse_digits(last_text);
    if (!suffix) return whole;
    if (*suffix == 0 || size == 0) return {ByteRange::Kind::unsatisfiable};
    range.first = *suffix >= size ? 0 : size - *suffix;
    range.last = size - 1;
    return range;
  }
  const auto first = parse_digits(first_text);
  if (!first) return whole;
  std::optional<std::uint64_t> last;
  if (!last_text.empty()) {
    last = parse_digits(last_text);
    if (!last || *last < *first) return whole;  // invalid syntax is ignored (RFC 9110 14.2)
  }
  if (*first >= size) return {ByteRange::Kind::unsatisfiable};
  range.first = *first;
  range.last = last && *last < size ? *last : size - 1;
  return range;
}

}  // namespace slopesph::service
