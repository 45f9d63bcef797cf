#include "api/schema_writer.h"

namespace slopesph::api {

namespace {

using nlohmann::json;
using spec::Field;
using spec::Kind;
using spec::ObjectSpec;

using spec::kMaxTagValueLength;

json object_schema(const ObjectSpec& spec);

std::string description(const Field& f) {
  const spec::Unit& unit = spec::find_unit(f.unit);
  if (unit.token.empty()) return f.doc;
  return f.doc + " Unit: " + std::string(unit.description) + ".";
}

void add_range(json& schema, const spec::Range& range) {
  if (range.min) schema[range.min_exclusive ? "exclusiveMinimum" : "minimum"] = *range.min;
  if (range.max) schema[range.max_exclusive ? "exclusiveMaximum" : "maximum"] = *range.max;
}

void add_size(json& schema, const spec::Size& size, const char* min_key, const char* max_key) {
  if (size.min > 0) schema[min_key] = size.min;
  if (size.max != spec::Size{}.max) schema[max_key] = size.max;
}

json form_schema(const spec::VariantSpec& variant, const spec::Form& form) {
  json schema = object_schema(form.object);
  if (variant.discriminator.empty()) return schema;
  json tag = {{"const", form.name}};
  if (&form == &variant.forms.front()) {
    tag["default"] = form.name;
  } else {
    schema["required"].push_back(variant.discriminator);
  }
  schema["properties"][variant.discriminator] = tag;
  return schema;
}

json variant_schema(const spec::VariantSpec& variant) {
  json schema = {{"type", "object"}, {"oneOf", json::array()}};
  for (const spec::Form& form : variant.forms)
    schema["oneOf"].push_back(form_schema(variant, form));
  return schema;
}

json list_items(const Field& f) {
  switch (f.kind) {
    case Kind::number_list: {
      json item = {{"type", "number"}};
      add_range(item, f.range);
      return item;
    }
    case Kind::point_list: {
      json coordinate = {{"type", "number"}};
      add_range(coordinate, f.range);
      return {{"type", "array"}, {"items", coordinate}, {"minItems", 2}, {"maxItems", 2}};
    }
    default:
      return object_schema(*f.object);
  }
}

json field_schema(const Field& f) {
  json schema;
  switch (f.kind) {
    case Kind::number:
    case Kind::integer:
      schema = {{"type", f.kind == Kind::number ? "number" : "integer"}};
      add_range(schema, f.range);
      break;
    case Kind::boolean:
      schema = {{"type", "boolean"}};
      break;
    case Kind::string:
      schema = {{"type", "string"}};
      add_size(schema, f.size, "minLength", "maxLength");
      if (!f.pattern.empty()) schema["pattern"] = f.pattern;
      if (!f.choices.empty()) schema["enum"] = f.choices;
      break;
    case Kind::object:
      schema = object_schema(*f.object);
      break;
    case Kind::variant:
      schema = variant_schema(*f.variant);
      break;
    case Kind::number_list:
    case Kind::point_list:
    case Kind::object_list:
      schema = {{"type", "array"}, {"items", list_items(f)}};
      add_size(schema, f.size, "minItems", "maxItems");
      break;
    case Kind::string_map:
      schema = {{"type", "object"},
                {"propertyNames", {{"pattern", f.pattern}}},
                {"additionalProperties", {{"type", "string"}, {"maxLength", kMaxTagValueLength}}}};
      add_size(schema, f.size, "minProperties", "maxProperties");
      break;
  }
  schema["description"] = description(f);
  if (!f.default_value.is_null()) schema["default"] = f.default_value;
  return schema;
}

json object_schema(const ObjectSpec& spec) {
  json schema = {{"type", "object"}, {"additionalProperties", false}};
  if (!spec.doc.empty()) schema["description"] = spec.doc;
  json properties = json::object();
  json required = json::array();
  for (const Field& f : spec.fields) {
    properties[f.key] = field_schema(f);
    if (f.required) required.push_back(f.key);
  }
  schema["properties"] = properties;
  if (!required.empty()) schema["required"] = required;
  json groups = json::array();
  for (const auto& group : spec.exactly_one_of) {
    json choices = json::array();
    for (const std::string& key : group) choices.push_back({{"required", {key}}});
    groups.push_back({{"oneOf", choices}});
  }
  // One group is a oneOf of the object itself; several must all hold at once.
  if (groups.size() == 1) schema["oneOf"] = groups[0]["oneOf"];
  if (groups.size() > 1) schema["allOf"] = groups;
  return schema;
}

}  // namespace

json write_schema(const ObjectSpec& root, const std::string& id, const std::string& title) {
  json schema = object_schema(root);
  schema["$schema"] = "https://json-schema.org/draft/2020-12/schema";
  schema["$id"] = id;
  schema["title"] = title;
  return schema;
}

}  // namespace slopesph::api
