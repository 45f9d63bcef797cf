#include "api/scenario_binder.h"

namespace slopesph::api {

namespace {

using nlohmann::json;
using spec::Field;
using spec::Kind;

json field_to_si(const Field& f, const json& value) {
  const double factor = spec::find_unit(f.unit).to_si;
  switch (f.kind) {
    case Kind::number:
      return value.get<double>() * factor;
    case Kind::number_list: {
      json out = json::array();
      for (const json& v : value) out.push_back(v.get<double>() * factor);
      return out;
    }
    case Kind::point_list: {
      json out = json::array();
      for (const json& p : value)
        out.push_back({p[0].get<double>() * factor, p[1].get<double>() * factor});
      return out;
    }
    case Kind::object_list: {
      json out = json::array();
      for (const json& item : value) out.push_back(to_si(*f.object, item));
      return out;
    }
    case Kind::object:
      return to_si(*f.object, value);
    case Kind::variant: {
      const spec::Form* form = spec::select_form(*f.variant, value);
      return form ? to_si(form->object, value) : value;
    }
    default:
      return value;
  }
}

}  // namespace

json to_si(const spec::ObjectSpec& spec, const json& object) {
  json out = object;
  for (const Field& f : spec.fields) {
    const auto it = object.find(f.key);
    if (it != object.end()) out[f.key] = field_to_si(f, *it);
  }
  return out;
}

void bind_document(const spec::ObjectSpec& spec, const json& walked, Scenario& scenario) {
  for (const Field& f : spec.fields) {
    const auto it = walked.find(f.key);
    if (it == walked.end()) continue;
    if (f.kind == Kind::object) {
      bind_document(*f.object, *it, scenario);
    } else if (f.kind == Kind::variant) {
      const spec::Form* form = spec::select_form(*f.variant, *it);
      if (!form) continue;
      if (form->select) form->select(scenario);
      bind_document(form->object, *it, scenario);
    } else if (f.sink) {
      f.sink(scenario, field_to_si(f, *it));
    }
  }
  if (spec.finish) spec.finish(scenario, to_si(spec, walked));
}

}  // namespace slopesph::api
