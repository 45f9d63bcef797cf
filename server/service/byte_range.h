// Single byte ranges (RFC 9110 section 14), validated here because cpp-httplib 0.11.4 answers
// out-of-range requests with 206 and a bogus Content-Range.
#pragma once

#include <cstdint>
#include <string>

namespace slopesph::service {

struct ByteRange {
  enum class Kind {
    whole,          // no Range, or one we ignore (not bytes, several ranges, malformed): 200
    partial,        // a satisfiable single range: 206
    unsatisfiable,  // 416
  };
  Kind kind = Kind::whole;
  std::uint64_t first = 0;  // inclusive
  std::uint64_t last = 0;   // inclusive
  std::uint64_t length() const { return last - first + 1; }
};

// `header` is the Range header's value ("" when absent), `size` the representation's length.
ByteRange parse_byte_range(const std::string& header, std::uint64_t size);

}  // namespace slopesph::service
