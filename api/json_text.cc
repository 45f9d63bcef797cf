#include "api/json_text.h"

#include <functional>
#include <set>
#include <string>
#include <vector>

namespace slopesph::api {
namespace {

// Length of the well-formed UTF-8 sequence at text[i] (RFC 3629: no overlong forms, no
// surrogates, nothing above U+10FFFF), or 0 when it is ill-formed.
std::size_t sequence_length(const std::string& text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char lead = byte(i);
  if (lead < 0x80) return 1;
  std::size_t length = 0;
  unsigned char low = 0x80, high = 0xBF;  // the allowed range of the second byte
  if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3;
    if (lead == 0xE0) low = 0xA0;   // overlong
    if (lead == 0xED) high = 0x9F;  // surrogates
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4;
    if (lead == 0xF0) low = 0x90;   // overlong
    if (lead == 0xF4) high = 0x8F;  // above U+10FFFF
  } else {
    return 0;
  }
  if (i + length > text.size()) return 0;
  if (byte(i + 1) < low || byte(i + 1) > high) return 0;
  for (std::size_t k = 2; k < length; ++k)
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
  return length;
}

// Where `text` first nests arrays and objects deeper than kMaxJsonDepth, as the parser's errors
// say it ("at line L, column C: ..."); empty when it never does. Why before parsing: the parser
// builds any depth, but copying or destroying a value recurses once per level, and tens of
// thousands of levels overflow the stack. Brackets inside strings do not count.
std::string nesting_error(const std::string& text) {
  int depth = 0;
  bool in_string = false, escaped = false;
  std::size_t line = 1, column = 0;
  for (const char c : text) {
    ++column;
    if (c == '\n') line += 1, column = 0;
    if (in_string) {
      if (escaped) escaped = false;
      else if (c == '\\') escaped = true;
      else if (c == '"') in_string = false;
      continue;
    }
    if (c == '"') in_string = true;
    else if (c == ']' || c == '}') --depth;
    else if ((c == '[' || c == '{') && ++depth > kMaxJsonDepth)
      return "nesting error at line " + std::to_string(line) + ", column " +
             std::to_string(column) + ": arrays and objects nest deeper than " +
             std::to_string(kMaxJsonDepth) + " levels; a scenario or sweep needs fewer than 10";
  }
  return {};
}

// RFC 6901 escaping of one reference token.
std::string pointer_token(const std::string& key) {
  std::string token;
  for (const char c : key) {
    if (c == '~') token += "~0";
    else if (c == '/') token += "~1";
    else token += c;
  }
  return token;
}

// Finds the first key repeated within one object, as the parser meets it. RFC 8259 leaves the
// meaning of a repeated name open and the parser keeps the last value, so a document that gives
// `amplitude_gal` twice would run with one of them and say nothing: the contract refuses it.
class RepeatedKeys {
 public:
  bool operator()(int, nlohmann::json::parse_event_t event, const nlohmann::json& parsed) {
    using Event = nlohmann::json::parse_event_t;
    switch (event) {
      case Event::object_start:
      case Event::array_start:
        count_element();
        levels_.push_back({event == Event::array_start, {}, {}, -1});
        break;
      case Event::object_end:
      case Event::array_end:
        levels_.pop_back();
        break;
      case Event::key:
        on_key(parsed.get<std::string>());
        break;
      case Event::value:
        count_element();
        break;
    }
    return true;
  }
  const std::string& error() const { return error_; }

 private:
  struct Level {
    bool array;
    std::set<std::string> keys;
    std::string key;  // the member being read
    long index;       // the element being read
  };
  void count_element() {
    if (!levels_.empty() && levels_.back().array) ++levels_.back().index;
  }
  void on_key(const std::string& key) {
    Level& object = levels_.back();
    object.key = key;
    if (object.keys.insert(key).second || !error_.empty()) return;
    std::string pointer;
    for (const Level& level : levels_) {
      pointer += '/';
      pointer += level.array ? std::to_string(level.index) : pointer_token(level.key);
    }
    error_ = "repeated key at " + pointer + ": each key may appear once in an object";
  }
  std::vector<Level> levels_;
  std::string error_;
};

}  // namespace

std::string valid_utf8(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t length = sequence_length(text, i);
    if (length == 0) {
      out += "\xEF\xBF\xBD";  // U+FFFD
      ++i;
    } else {
      out.append(text, i, length);
      i += length;
    }
  }
  return out;
}

std::string utf8_prefix(const std::string& text, std::size_t bytes) {
  if (text.size() <= bytes) return text;
  std::size_t cut = bytes;
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;
  return text.substr(0, cut);
}

ParsedText parse_json_text(const std::string& text) {
  ParsedText parsed;
  parsed.error = nesting_error(text);
  if (!parsed.error.empty()) return parsed;
  try {
    RepeatedKeys repeated;
    nlohmann::json document = nlohmann::json::parse(text, std::ref(repeated));
    if (!repeated.error().empty()) {
      parsed.error = valid_utf8(utf8_prefix(repeated.error(), 300));
      return parsed;
    }
    parsed.document = std::move(document);
  } catch (const nlohmann::json::exception& error) {
    // what() reads "[json.exception.parse_error.101] parse error at line 3, column 5: ..." or
    // "[json.exception.out_of_range.406] number overflow parsing '1e999'"; the id is ours to drop.
    std::string detail = error.what();
    const std::size_t start = detail.find("] ");
    if (start != std::string::npos) detail = detail.substr(start + 2);
    parsed.error = valid_utf8(utf8_prefix(detail, 300));
  }
  return parsed;
}

}  // namespace slopesph::api
