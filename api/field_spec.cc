#include "api/field_spec.h"

#include <cmath>
#include <stdexcept>

#include "api/field_error.h"  // format_number

namespace slopesph::api::spec {

const char* kind_name(Kind kind) {
  switch (kind) {
    case Kind::number:
      return "number";
    case Kind::integer:
      return "integer";
    case Kind::boolean:
      return "boolean";
    case Kind::string:
      return "string";
    case Kind::object:
    case Kind::variant:
    case Kind::string_map:
      return "object";
    case Kind::number_list:
    case Kind::point_list:
    case Kind::object_list:
      return "array";
  }
  return "value";
}

const std::vector<Unit>& all_units() {
  static const std::vector<Unit> units = {
      {"", 1.0, ""},
      {"m", 1.0, "m (metres)"},
      {"deg", kPi / 180.0, "deg (degrees)"},
      {"pa", 1.0, "Pa (pascals)"},
      {"kg_m3", 1.0, "kg/m^3"},
      {"s", 1.0, "s (seconds)"},
      {"hz", 1.0, "Hz (cycles per second)"},
      {"gal", kGal, "gal (cm/s^2)"},
      {"g", kStandardGravity, "g (standard gravity, 9.80665 m/s^2)"},
      {"m_s2", 1.0, "m/s^2"},
      {"per_s", 1.0, "1/s"},
  };
  return units;
}

const Unit& find_unit(std::string_view token) {
  for (const Unit& unit : all_units())
    if (unit.token == token) return unit;
  throw std::logic_error("undeclared unit token '" + std::string(token) + "'");
}

bool Range::contains(double value) const {
  if (min && (min_exclusive ? value <= *min : value < *min)) return false;
  if (max && (max_exclusive ? value >= *max : value > *max)) return false;
  return true;
}

std::string Range::describe() const {
  if (min && max) {
    return "in " + std::string(min_exclusive ? "(" : "[") + format_number(*min) + ", " +
           format_number(*max) + (max_exclusive ? ")" : "]");
  }
  if (min) return (min_exclusive ? "> " : ">= ") + format_number(*min);
  if (max) return (max_exclusive ? "< " : "<= ") + format_number(*max);
  return "";
}

Range at_least(double min) { return {min, std::nullopt, false, false}; }
Range above(double min) { return {min, std::nullopt, true, false}; }
Range closed(double min, double max) { return {min, max, false, false}; }
Range open(double min, double max) { return {min, max, true, true}; }
Range half_open(double min, double max) { return {min, max, false, true}; }
Range open_closed(double min, double max) { return {min, max, true, false}; }

const Form* select_form(const VariantSpec& variant, const json& object) {
  if (!variant.discriminator.empty()) {
    const auto type = object.find(variant.discriminator);
    if (type == object.end()) return &variant.forms.front();
    if (!type->is_string()) return nullptr;
    for (const Form& form : variant.forms)
      if (form.name == type->get<std::string>()) return &form;
    return nullptr;
  }
  const Form* chosen = nullptr;
  for (const Form& form : variant.forms) {
    bool uses_form = false;
    for (const Field& field : form.object.fields) uses_form |= object.contains(field.key);
    if (!uses_form) continue;
    if (chosen) return nullptr;  // keys of two forms
    chosen = &form;
  }
  return chosen ? chosen : &variant.forms.front();
}

Field number(std::string key, std::string unit, json default_value, Range range, std::string doc,
             NumberSink sink) {
  find_unit(unit);  // fail at start-up, not at parse time, on a typo in a table
  Field field{.key = std::move(key),
              .kind = Kind::number,
              .unit = std::move(unit),
              .default_value = std::move(default_value),
              .range = range,
              .doc = std::move(doc)};
  if (sink) field.sink = [sink](Scenario& s, const json& v) { sink(s, v.get<double>()); };
  return field;
}

Field integer(std::string key, json default_value, Range range, std::string doc,
              std::function<void(Scenario&, long)> sink) {
  Field field{.key = std::move(key),
              .kind = Kind::integer,
              .default_value = std::move(default_value),
              .range = range,
              .doc = std::move(doc)};
  if (sink) field.sink = [sink](Scenario& s, const json& v) { sink(s, v.get<long>()); };
  return field;
}

Field boolean(std::string key, bool default_value, std::string doc,
              std::function<void(Scenario&, bool)> sink) {
  Field field{.key = std::move(key),
              .kind = Kind::boolean,
              .default_value = default_value,
              .doc = std::move(doc)};
  if (sink) field.sink = [sink](Scenario& s, const json& v) { sink(s, v.get<bool>()); };
  return field;
}

Field text(std::string key, json default_value, Size size, std::string pattern, std::string doc,
           std::function<void(Scenario&, const std::string&)> sink) {
  Field field{.key = std::move(key),
              .kind = Kind::string,
              .default_value = std::move(default_value),
              .size = size,
              .pattern = std::move(pattern),
              .doc = std::move(doc)};
  if (sink) field.sink = [sink](Scenario& s, const json& v) { sink(s, v.get<std::string>()); };
  return field;
}

Field choice(std::string key, std::string default_value, std::vector<std::string> choices,
             std::string doc, std::function<void(Scenario&, const std::string&)> sink) {
  Field field =
      text(std::move(key), std::move(default_value), {}, "", std::move(doc), std::move(sink));
  field.choices = std::move(choices);
  return field;
}

Field object(std::string key, const ObjectSpec& spec, std::string doc) {
  return Field{.key = std::move(key), .kind = Kind::object, .doc = std::move(doc), .object = &spec};
}

Field variant(std::string key, const VariantSpec& spec, json default_value, std::string doc) {
  return Field{.key = std::move(key),
               .kind = Kind::variant,
               .default_value = std::move(default_value),
               .doc = std::move(doc),
               .variant = &spec};
}

Field required(Field field) {
  field.default_value = nullptr;
  field.required = true;
  return field;
}

std::string pointer_token(std::string_view key) {
  std::string token;
  for (const char c : key) {
    if (c == '~')
      token += "~0";
    else if (c == '/')
      token += "~1";
    else
      token += c;
  }
  return token;
}

}  // namespace slopesph::api::spec
