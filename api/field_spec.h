// The scenario document declared once (style.md point 6): every field with its JSON key, type,
// unit, default, allowed range and doc. Three generic passes are driven by these declarations:
// the walker (types, ranges, unknown keys, defaults: document_walker.h), the schema writer
// (JSON Schema draft 2020-12: schema_writer.h) and the binder (document -> typed SI Scenario).
#pragma once

#include <cstddef>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "solver/scenario.h"

namespace slopesph::api::spec {

using nlohmann::json;

// Longest value of a top-level tag, in characters: checked by the walker, stated in the schema.
constexpr std::size_t kMaxTagValueLength = 256;

enum class Kind {
  number,   // JSON number, scaled to SI by the unit
  integer,  // JSON integer (or a number with no fractional part)
  boolean,
  string,
  object,       // nested ObjectSpec
  variant,      // one of several object forms (VariantSpec)
  number_list,  // array of numbers, scaled to SI by the unit
  point_list,   // array of [x, y], scaled to SI by the unit
  object_list,  // array of ObjectSpec items
  string_map,   // object of string -> string
};
const char* kind_name(Kind kind);  // the JSON type a user sees in messages: "number", "array", ...

// A JSON key's unit: the key ends in "_" + token (style.md point 7).
struct Unit {
  std::string_view token;        // "m", "deg", "gal", ...; "" when dimensionless
  double to_si;                  // SI value = document value * to_si
  std::string_view description;  // for schema descriptions
};
// Throws std::logic_error for a token nobody declared (a programming error, not user input).
const Unit& find_unit(std::string_view token);
const std::vector<Unit>& all_units();

// Allowed values of a number: an interval, each end open or closed or absent.
struct Range {
  std::optional<double> min, max;
  bool min_exclusive = false, max_exclusive = false;

  bool contains(double value) const;
  std::string describe() const;  // "in (0, 0.5)", "> 0", "<= 90", "" when unbounded
};
Range at_least(double min);                 // [min, inf)
Range above(double min);                    // (min, inf)
Range closed(double min, double max);       // [min, max]
Range open(double min, double max);         // (min, max)
Range half_open(double min, double max);    // [min, max)
Range open_closed(double min, double max);  // (min, max]

// Length of a string, items of a list, entries of a map.
struct Size {
  std::size_t min = 0;
  std::size_t max = std::numeric_limits<std::size_t>::max();
};

struct ObjectSpec;
struct VariantSpec;

// Receives a validated value (or a whole object, for ObjectSpec::finish) converted to SI.
using Sink = std::function<void(Scenario&, const json& si_value)>;

struct Field {
  std::string key;
  Kind kind = Kind::number;
  std::string unit;    // unit token; "" when dimensionless
  json default_value;  // in document units; null: none (objects: walked as {})
  bool required = false;
  // Objects: absent stays absent (no object of defaults is walked in its place), for an object
  // whose presence means something, as water_table's.
  bool optional_object = false;
  Range range;                       // numbers, integers, items of number lists
  Size size;                         // strings (characters), lists (items), maps (entries)
  std::string pattern;               // strings, keys of string maps: an anchored ECMAScript regex
  std::vector<std::string> choices;  // strings: the allowed values, when a closed set
  std::string doc;
  const ObjectSpec* object = nullptr;    // object, object_list items
  const VariantSpec* variant = nullptr;  // variant
  Sink sink;                             // where the value goes in the Scenario; may be empty
};

struct ObjectSpec {
  std::string doc;
  std::vector<Field> fields;
  std::vector<std::vector<std::string>> exactly_one_of;  // groups of keys: exactly one present
  Sink finish;  // receives the whole object (SI) after the fields' sinks, e.g. to combine them
};

struct Form {
  std::string name;   // the discriminator's value; a label where the keys pick the form
  ObjectSpec object;  // without the discriminator, which the passes add
  std::function<void(Scenario&)> select;  // called before the form's sinks
};

struct VariantSpec {
  std::string discriminator;  // e.g. "type"; "" when the keys used pick the form
  std::vector<Form> forms;    // forms[0] is the default
};

// The form a (well-typed) object selects, or nullptr when its discriminator names no form or
// its keys mix several forms. Without a discriminator nor any form's key: forms[0].
const Form* select_form(const VariantSpec& variant, const json& object);

// Terse constructors for the tables.
using NumberSink = std::function<void(Scenario&, double si)>;
Field number(std::string key, std::string unit, json default_value, Range range, std::string doc,
             NumberSink sink = {});
Field integer(std::string key, json default_value, Range range, std::string doc,
              std::function<void(Scenario&, long)> sink = {});
Field boolean(std::string key, bool default_value, std::string doc,
              std::function<void(Scenario&, bool)> sink = {});
Field text(std::string key, json default_value, Size size, std::string pattern, std::string doc,
           std::function<void(Scenario&, const std::string&)> sink = {});
// A string from a closed set, e.g. "roller" | "periodic".
Field choice(std::string key, std::string default_value, std::vector<std::string> choices,
             std::string doc, std::function<void(Scenario&, const std::string&)> sink = {});
Field object(std::string key, const ObjectSpec& spec, std::string doc);
Field variant(std::string key, const VariantSpec& spec, json default_value, std::string doc);
Field required(Field field);  // the same field, without a default and required

// RFC 6901: "~" -> "~0", "/" -> "~1".
std::string pointer_token(std::string_view key);

}  // namespace slopesph::api::spec
