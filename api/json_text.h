// JSON text from outside (a request body, a file): parsed into a document, or one sentence saying
// why not, for every way the text can be wrong (syntax, ill-formed UTF-8, a number beyond a
// double's range, nesting beyond kMaxJsonDepth, a key repeated within an object), and safe to put into a JSON reply whatever bytes the text held.
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace slopesph::api {

struct ParsedText {
  std::optional<nlohmann::json> document;  // empty when `error` is set
  std::string error;  // e.g. "parse error at line 1, column 9: syntax error ..."; valid UTF-8
};

// The deepest nesting of arrays and objects accepted: scenarios and sweeps (and a process
// execution wrapping either) nest fewer than 10 levels.
inline constexpr int kMaxJsonDepth = 64;

ParsedText parse_json_text(const std::string& text);

// `text` with every ill-formed UTF-8 sequence replaced by U+FFFD (the replacement character).
std::string valid_utf8(const std::string& text);

// At most `bytes` bytes of `text`, cut before a code point rather than inside one.
std::string utf8_prefix(const std::string& text, std::size_t bytes);

}  // namespace slopesph::api
