// The soils of the scenario document: `material` (one soil, the seed's uniform slope), or
// `materials` (several named soils) with `material_zones` that place them (layered ground). Each
// material field is declared once, in soil_fields(), and serves both forms. Defaults: seed paper
// Table 1.
#include <limits>

#include "api/scenario_fields.h"

namespace slopesph::api {

using namespace spec;

namespace {

constexpr double kMaxLength = 1.0e4;  // m, as the geometry's bound

// A number field of a material: key, unit, default (document units), range, doc, member.
struct SoilField {
  const char* key;
  const char* unit;
  json default_value;
  Range range;
  const char* doc;
  double Material::*member;
};

const std::vector<SoilField>& soil_fields() {
  static const std::vector<SoilField> fields = {
      {"density_kg_m3", "kg_m3", 1610, open_closed(0, 1.0e5),
       "Bulk density; with a water table, the (dry or moist) density above it.",
       &Material::density},
      {"saturated_density_kg_m3", "kg_m3", nullptr, open_closed(0, 1.0e5),
       "Bulk density below the water table (water_table); density_kg_m3 is then the density "
       "above it. Not below density_kg_m3. Absent: density_kg_m3.",
       &Material::saturated_density},
      {"youngs_modulus_pa", "pa", 3.89e8, open_closed(0, 1.0e13), "Young's modulus E.",
       &Material::youngs_modulus},
      {"poisson_ratio", "", 0.466, open(0, 0.5), "Poisson's ratio (plane strain).",
       &Material::poisson_ratio},
      {"cohesion_peak_pa", "pa", 143300, closed(0, 1.0e10), "Peak cohesion c_p.",
       &Material::cohesion_peak},
      {"friction_angle_peak_deg", "deg", 5.9, half_open(0, 90),
       "Peak internal friction angle phi_p.", &Material::friction_angle_peak},
      {"cohesion_residual_pa", "pa", 103100, closed(0, 1.0e10),
       "Residual cohesion c_R, used once a particle has reached the peak failure line; not "
       "above cohesion_peak_pa.",
       &Material::cohesion_residual},
      {"friction_angle_residual_deg", "deg", 5.9, half_open(0, 90),
       "Residual internal friction angle phi_R; not above friction_angle_peak_deg.",
       &Material::friction_angle_residual},
      {"dilation_angle_deg", "deg", 0, half_open(0, 90),
       "Dilation angle of the non-associated flow rule; not above the friction angles.",
       &Material::dilation_angle},
      {"tensile_strength_pa", "pa", nullptr, closed(0, 1.0e10),
       "Tension cut-off: the largest principal stress (tension positive) stays at or below it. "
       "Absent: none besides the Mohr-Coulomb apex c cot(phi).",
       &Material::tensile_strength},
      {"softening_plastic_strain", "", nullptr, open_closed(0, 10),
       "Accumulated plastic shear strain over which cohesion and friction soften linearly from "
       "peak to residual. Absent: the seed's drop at first yield.",
       &Material::softening_plastic_strain},
  };
  return fields;
}

constexpr const char* kSoilDoc =
    "Elastic, Mohr-Coulomb soil whose strength drops from peak to residual once a particle first "
    "fails (seed eq. 17, Table 1). Residual strength may not exceed peak, and the dilation angle "
    "may not exceed the friction angles.";

// `material`: its values go straight into the scenario's only material.
std::vector<Field> single_soil_fields() {
  std::vector<Field> out;
  for (const SoilField& f : soil_fields()) {
    const auto member = f.member;
    out.push_back(number(f.key, f.unit, f.default_value, f.range, f.doc,
                         [member](Scenario& s, double v) { s.materials.front().*member = v; }));
  }
  return out;
}

const ObjectSpec& named_soil_spec() {
  static const ObjectSpec spec = [] {
    ObjectSpec s{.doc = std::string(kSoilDoc) + " Named, for material_zones and the results."};
    s.fields.push_back(required(text("name", nullptr, {1, 64}, "^[A-Za-z0-9_.-]+$",
                                     "Unique name of the material.")));
    for (const SoilField& f : soil_fields())
      s.fields.push_back(number(f.key, f.unit, f.default_value, f.range, f.doc));
    return s;
  }();
  return spec;
}

// The SI items of `materials`, in order; absent optional values keep Material's defaults.
void bind_materials(Scenario& s, const json& items) {
  s.materials.clear();
  for (const json& item : items) {
    Material m;
    m.name = item.at("name").get<std::string>();
    for (const SoilField& f : soil_fields())
      if (item.contains(f.key)) m.*f.member = item.at(f.key).get<double>();
    s.materials.push_back(m);
  }
}

// A zone naming no material of the list gets an index past its end, which the consistency rules
// report at the zone's pointer (scenario_checks.cc).
MaterialIndex material_index(const Scenario& s, const std::string& name) {
  for (std::size_t k = 0; k < s.materials.size(); ++k)
    if (s.materials[k].name == name) return static_cast<MaterialIndex>(k);
  return std::numeric_limits<MaterialIndex>::max();
}

void bind_zones(Scenario& s, const json& items) {
  s.material_zones.clear();
  for (const json& item : items) {
    MaterialZone zone;
    zone.material = material_index(s, item.at("material").get<std::string>());
    if (item.contains("elevation_range_m")) {
      zone.bottom = item.at("elevation_range_m")[0].get<double>();
      zone.top = item.at("elevation_range_m")[1].get<double>();
    }
    for (const json& p : item.value("vertices_m", json::array()))
      zone.vertices.emplace_back(p[0].get<double>(), p[1].get<double>());
    s.material_zones.push_back(zone);
  }
}

const ObjectSpec& zone_spec() {
  static const ObjectSpec spec{
      .doc = "Where one of `materials` lies: a horizontal layer between two elevations, or a "
             "polygonal region. A particle takes the material of the last zone that contains the "
             "point it starts at, and the first of `materials` where none does.",
      .fields =
          {
              required(text("material", nullptr, {1, 64}, "", "Name of one of `materials`.")),
              Field{.key = "elevation_range_m",
                    .kind = Kind::number_list,
                    .unit = "m",
                    .range = closed(-kMaxLength, kMaxLength),
                    .size = {2, 2},
                    .doc = "[bottom, top]: a layer, bottom <= y < top (y = 0 on the rigid base)."},
              Field{.key = "vertices_m",
                    .kind = Kind::point_list,
                    .unit = "m",
                    .range = closed(-kMaxLength, kMaxLength),
                    .size = {3, 1000},
                    .doc = "Vertices [x, y] of a simple polygon: a region of any shape."},
          },
      .exactly_one_of = {{"elevation_range_m", "vertices_m"}}};
  return spec;
}

}  // namespace

const ObjectSpec& material_spec() {
  static const ObjectSpec spec{.doc = kSoilDoc, .fields = single_soil_fields()};
  return spec;
}

Field materials_field() {
  return Field{.key = "materials",
               .kind = Kind::object_list,
               .size = {1, 16},
               .doc = "Several soils instead of `material` (give one or the other), placed by "
                      "`material_zones`; the first lies wherever no zone does.",
               .object = &named_soil_spec(),
               .sink = bind_materials};
}

Field material_zones_field() {
  return Field{.key = "material_zones",
               .kind = Kind::object_list,
               .size = {0, 64},
               .doc = "Where each of `materials` lies; later zones override earlier ones.",
               .object = &zone_spec(),
               .sink = bind_zones};
}

}  // namespace slopesph::api
