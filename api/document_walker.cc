#include "api/document_walker.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <regex>
#include <string>

#include "api/json_text.h"
#include "api/key_suggestion.h"

namespace slopesph::api {

namespace {

using nlohmann::json;
using spec::Field;
using spec::Kind;
using spec::ObjectSpec;

using spec::kMaxTagValueLength;
constexpr double kLargestExactInteger = 9007199254740992.0;  // 2^53

std::string shown(const json& value) {
  if (value.is_array()) return "an array";
  if (value.is_object()) return "an object";
  if (value.is_null()) return "null";
  std::string text = value.dump();
  if (text.size() > 40) text = utf8_prefix(text, 37) + "...";
  return std::string(value.type_name()) + " " + text;
}

std::string quoted_list(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "'" : ", '") + name + "'";
  return text;
}

// Characters as JSON Schema counts them (code points), not UTF-8 bytes.
std::size_t code_points(const std::string& text) {
  std::size_t count = 0;
  for (const char c : text) count += (static_cast<unsigned char>(c) & 0xC0) != 0x80;
  return count;
}

bool is_integral(const json& value) {
  if (value.is_number_integer()) return true;
  if (!value.is_number_float()) return false;
  const double v = value.get<double>();
  return std::floor(v) == v && std::abs(v) < kLargestExactInteger;
}

bool matches(const std::string& pattern, const std::string& text) {
  return pattern.empty() || std::regex_search(text, std::regex(pattern));
}

std::string size_message(const spec::Size& size, std::size_t got, const char* what) {
  if (size.min == size.max)
    return "must have exactly " + std::to_string(size.min) + " " + what + ", got " +
           std::to_string(got);
  if (got < size.min)
    return "must have at least " + std::to_string(size.min) + " " + what + ", got " +
           std::to_string(got);
  return "must have at most " + std::to_string(size.max) + " " + what + ", got " +
         std::to_string(got);
}

bool fits(const spec::Size& size, std::size_t n) { return size.min <= n && n <= size.max; }

// The forms of `variant` that declare `key`.
std::vector<std::string> forms_with_key(const spec::VariantSpec& variant, const std::string& key) {
  std::vector<std::string> names;
  for (const spec::Form& form : variant.forms)
    for (const Field& f : form.object.fields)
      if (f.key == key) names.push_back(form.name);
  return names;
}

// Errors listed per document: a 5 MB record of bad numbers would otherwise give a million
// errors, a 126 MB answer and 1.5 GB of memory to build it. Those past the cap are counted, and
// one last entry says how many were left out.
constexpr std::size_t kMaxListedErrors = 100;

class Walker {
 public:
  explicit Walker(std::vector<FieldError>& errors) : errors_(errors) {}
  ~Walker() {
    if (unlisted_ > 0) {
      errors_.push_back({"",
                         "and " + std::to_string(unlisted_) + " more problems of the same " +
                             "kinds (only the first " + std::to_string(kMaxListedErrors) +
                             " are listed)",
                         unlisted_});
    }
  }
  Walker(const Walker&) = delete;
  Walker& operator=(const Walker&) = delete;

  // `variant`: the variant whose form `spec` is, so that a key of another form says so.
  json object(const ObjectSpec& spec, const json& value, const std::string& pointer,
              const std::string& skip_key = "", const std::string& form_label = "",
              const spec::VariantSpec* variant = nullptr) {
    json out = json::object();
    for (const Field& f : spec.fields) {
      const auto it = value.find(f.key);
      const json* given = it == value.end() ? nullptr : &*it;
      if (auto result = field(f, given, pointer + "/" + spec::pointer_token(f.key)))
        out[f.key] = std::move(*result);
    }
    report_unknown_keys(spec, value, pointer, skip_key, form_label, variant);
    for (const auto& group : spec.exactly_one_of) check_exactly_one(group, value, pointer);
    return out;
  }

 private:
  void error(const std::string& pointer, std::string message) {
    ++found_;
    if (errors_.size() < kMaxListedErrors) {
      errors_.push_back({pointer, std::move(message)});
    } else {
      ++unlisted_;
    }
  }

  std::optional<json> field(const Field& f, const json* value, const std::string& pointer) {
    if (!value) return absent(f, pointer);
    const std::size_t errors_before = found_;
    std::optional<json> result = present(f, *value, pointer);
    // A nested object keeps its good values: its walk already put defaults in place of bad ones.
    const bool nested = f.kind == Kind::object || f.kind == Kind::variant;
    if (result && nested) return result;
    if (found_ != errors_before) return fallback(f, pointer);
    return result;
  }

  std::optional<json> absent(const Field& f, const std::string& pointer) {
    if (f.required) {
      error(pointer, "missing required key '" + f.key + "'");
      return std::nullopt;
    }
    return fallback(f, pointer);
  }

  // The default that stands in for an absent or wrong value. Tables are valid: no errors here.
  std::optional<json> fallback(const Field& f, const std::string& pointer) {
    if (f.kind == Kind::object && f.optional_object) return std::nullopt;
    if (f.kind == Kind::object) return object(*f.object, json::object(), pointer);
    if (f.kind == Kind::variant)
      return variant(f, f.default_value.is_null() ? json::object() : f.default_value, pointer);
    if (f.default_value.is_null()) return std::nullopt;
    return f.default_value;
  }

  std::optional<json> present(const Field& f, const json& v, const std::string& pointer) {
    switch (f.kind) {
      case Kind::number:
        if (!v.is_number()) return type_error(f, v, pointer);
        check_range(f.range, v, pointer);
        return v;
      case Kind::integer:
        if (!is_integral(v)) return type_error(f, v, pointer);
        if (!check_range(f.range, v, pointer)) return std::nullopt;
        return json(std::lround(v.get<double>()));
      case Kind::boolean:
        if (!v.is_boolean()) return type_error(f, v, pointer);
        return v;
      case Kind::string:
        if (!v.is_string()) return type_error(f, v, pointer);
        check_string(f, v.get<std::string>(), pointer);
        return v;
      case Kind::object:
        if (!v.is_object()) return type_error(f, v, pointer);
        return object(*f.object, v, pointer);
      case Kind::variant:
        if (!v.is_object()) return type_error(f, v, pointer);
        return variant(f, v, pointer);
      case Kind::number_list:
        return number_list(f, v, pointer);
      case Kind::point_list:
        return point_list(f, v, pointer);
      case Kind::object_list:
        return object_list(f, v, pointer);
      case Kind::string_map:
        return string_map(f, v, pointer);
    }
    return std::nullopt;
  }

  std::optional<json> type_error(const Field& f, const json& v, const std::string& pointer) {
    const std::string expected = spec::kind_name(f.kind);
    const bool vowel =
        expected.front() == 'a' || expected.front() == 'i' || expected.front() == 'o';
    error(pointer, "must be " + std::string(vowel ? "an " : "a ") + expected + ", got " + shown(v));
    return std::nullopt;
  }

  bool check_range(const spec::Range& range, const json& v, const std::string& pointer) {
    if (range.contains(v.get<double>())) return true;
    error(pointer, "must be " + range.describe() + ", got " + v.dump());
    return false;
  }

  void check_string(const Field& f, const std::string& text, const std::string& pointer) {
    if (!f.choices.empty() &&
        std::find(f.choices.begin(), f.choices.end(), text) == f.choices.end())
      error(pointer, "must be one of " + quoted_list(f.choices) + ", got \"" + text + "\"");
    else if (!fits(f.size, code_points(text)))
      error(pointer, size_message(f.size, code_points(text), "characters"));
    else if (!matches(f.pattern, text))
      error(pointer, "must match the pattern " + f.pattern + ", got \"" + text + "\"");
  }

  std::optional<json> variant(const Field& f, const json& v, const std::string& pointer) {
    const spec::VariantSpec& vs = *f.variant;
    const spec::Form* form = spec::select_form(vs, v);
    if (!form) {
      std::vector<std::string> names;
      for (const spec::Form& candidate : vs.forms) names.push_back(candidate.name);
      if (!vs.discriminator.empty()) {
        error(pointer + "/" + vs.discriminator,
              "must be one of " + quoted_list(names) + ", got " + shown(v.at(vs.discriminator)));
      } else {
        error(pointer, "mixes the keys of several forms (" + quoted_list(names) +
                           "); give the keys of one form only");
      }
      return std::nullopt;
    }
    const std::string label =
        vs.discriminator.empty() ? "" : " for " + vs.discriminator + " '" + form->name + "'";
    json out = object(form->object, v, pointer, vs.discriminator, label, &vs);
    if (!vs.discriminator.empty()) out[vs.discriminator] = form->name;
    return out;
  }

  std::optional<json> number_list(const Field& f, const json& v, const std::string& pointer) {
    if (!v.is_array()) return type_error(f, v, pointer);
    if (!fits(f.size, v.size())) error(pointer, size_message(f.size, v.size(), "values"));
    for (std::size_t i = 0; i < v.size(); ++i) {
      const std::string item = pointer + "/" + std::to_string(i);
      if (!v[i].is_number())
        error(item, "must be a number, got " + shown(v[i]));
      else
        check_range(f.range, v[i], item);
    }
    return v;
  }

  std::optional<json> point_list(const Field& f, const json& v, const std::string& pointer) {
    if (!v.is_array()) return type_error(f, v, pointer);
    if (!fits(f.size, v.size())) error(pointer, size_message(f.size, v.size(), "points"));
    for (std::size_t i = 0; i < v.size(); ++i) {
      const json& p = v[i];
      const std::string item = pointer + "/" + std::to_string(i);
      if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number()) {
        error(item, "must be a point [x, y] of two numbers, got " + shown(p));
        continue;
      }
      check_range(f.range, p[0], item + "/0");
      check_range(f.range, p[1], item + "/1");
    }
    return v;
  }

  std::optional<json> object_list(const Field& f, const json& v, const std::string& pointer) {
    if (!v.is_array()) return type_error(f, v, pointer);
    if (!fits(f.size, v.size())) error(pointer, size_message(f.size, v.size(), "items"));
    json out = json::array();
    for (std::size_t i = 0; i < v.size(); ++i) {
      const std::string item = pointer + "/" + std::to_string(i);
      if (!v[i].is_object())
        error(item, "must be an object, got " + shown(v[i]));
      else
        out.push_back(object(*f.object, v[i], item));
    }
    return out;
  }

  std::optional<json> string_map(const Field& f, const json& v, const std::string& pointer) {
    if (!v.is_object()) return type_error(f, v, pointer);
    if (!fits(f.size, v.size())) error(pointer, size_message(f.size, v.size(), "entries"));
    for (const auto& [key, value] : v.items()) {
      const std::string item = pointer + "/" + spec::pointer_token(key);
      if (!matches(f.pattern, key))
        error(item, "key \"" + key + "\" must match the pattern " + f.pattern);
      if (!value.is_string())
        error(item, "must be a string, got " + shown(value));
      else if (code_points(value.get<std::string>()) > kMaxTagValueLength)
        error(item, "must have at most " + std::to_string(kMaxTagValueLength) + " characters");
    }
    return v;
  }

  void report_unknown_keys(const ObjectSpec& spec, const json& value, const std::string& pointer,
                           const std::string& skip_key, const std::string& form_label,
                           const spec::VariantSpec* variant) {
    std::vector<std::string> known;
    if (!skip_key.empty()) known.push_back(skip_key);
    for (const Field& f : spec.fields) known.push_back(f.key);
    for (const auto& item : value.items()) {
      if (std::find(known.begin(), known.end(), item.key()) != known.end()) continue;
      const std::vector<std::string> owners =
          variant ? forms_with_key(*variant, item.key()) : std::vector<std::string>{};
      if (!owners.empty() && !variant->discriminator.empty()) {
        error(pointer + "/" + spec::pointer_token(item.key()),
              "key '" + item.key() + "' is not used" + form_label +
                  ": it is only meaningful with " + variant->discriminator + " " +
                  quoted_list(owners));
        continue;
      }
      const std::optional<std::string> meant = suggest_key(item.key(), known);
      const std::string hint =
          meant ? "did you mean '" + *meant + "'?" : "expected one of " + quoted_list(known);
      error(pointer + "/" + spec::pointer_token(item.key()),
            "unknown key '" + item.key() + "'" + form_label + "; " + hint);
    }
  }

  void check_exactly_one(const std::vector<std::string>& group, const json& value,
                         const std::string& pointer) {
    std::vector<std::string> given;
    for (const std::string& key : group)
      if (value.contains(key)) given.push_back(key);
    if (given.empty()) error(pointer, "needs exactly one of " + quoted_list(group));
    for (std::size_t i = 1; i < given.size(); ++i)
      error(pointer + "/" + spec::pointer_token(given[i]),
            "give only one of " + quoted_list(group) + "; '" + given[0] + "' is given too");
  }

  std::vector<FieldError>& errors_;
  std::size_t found_ = 0;     // every error found, listed or not
  std::size_t unlisted_ = 0;  // found past kMaxListedErrors
};

}  // namespace

json walk_document(const ObjectSpec& spec, const json& document, std::vector<FieldError>& errors) {
  if (!document.is_object()) {
    errors.push_back({"", "a scenario must be a JSON object, got " + shown(document)});
    return Walker(errors).object(spec, json::object(), "");
  }
  return Walker(errors).object(spec, document, "");
}

}  // namespace slopesph::api
