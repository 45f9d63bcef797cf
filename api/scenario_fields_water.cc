// The water table of the scenario document (solver/pore_pressure.h): a phreatic line, the water's
// density and how the pressure head follows from the line. Each material's saturated density is
// one of the soil fields (scenario_fields_materials.cc). Absent: dry ground, as before.
#include "api/scenario_fields.h"

namespace slopesph::api {

using namespace spec;

namespace {

constexpr double kMaxLength = 1.0e4;  // m, as the geometry's bound

void bind_vertices(Scenario& s, const json& points) {
  s.water_table.vertices.clear();
  for (const json& p : points)
    s.water_table.vertices.emplace_back(p[0].get<double>(), p[1].get<double>());
}

const ObjectSpec& water_table_spec() {
  static const ObjectSpec spec{
      .doc =
          "A water table: the phreatic line, below which the soil is saturated (each material's "
          "saturated_density_kg_m3) and carries a drained pore pressure u, zero above it. The "
          "soil's strength and stiffness act on the effective stress sigma' = sigma + u I "
          "(compression negative); u ramps with gravity during gravity loading and stays as it "
          "is while the ground shakes (no pore-pressure generation).",
      .fields = {
          required(Field{
              .key = "vertices_m",
              .kind = Kind::point_list,
              .unit = "m",
              .range = closed(-kMaxLength, kMaxLength),
              .size = {2, 1000},
              .doc = "Vertices [x, y] of the phreatic line, x strictly increasing, from the "
                     "soil's left edge to its right edge (or beyond: past its last vertex the "
                     "line is held level); nowhere above the ground surface (ponded water is "
                     "not modelled).",
              .sink = bind_vertices}),
          number("water_density_kg_m3", "kg_m3", 1000, open_closed(0, 1.0e4),
                 "Density of the pore water rho_w.",
                 [](Scenario& s, double v) { s.water_table.water_density = v; }),
          choice("pore_pressure", "hydrostatic", {"hydrostatic", "parallel_seepage"},
                 "\"hydrostatic\": u = rho_w g (y_line(x) - y), the head of still water (exact "
                 "for a level line). \"parallel_seepage\": u = rho_w g (y_line(x) - y) "
                 "cos^2(t), t the inclination of the line above the point: steady seepage "
                 "parallel to a straight line, whose equipotentials are normal to it (the "
                 "hydrostatic head overestimates that u by 1 / cos^2(t)).",
                 [](Scenario& s, const std::string& v) {
                   s.water_table.head = v == "parallel_seepage" ? WaterTable::Head::parallel_seepage
                                                                : WaterTable::Head::hydrostatic;
                 }),
      }};
  return spec;
}

}  // namespace

Field water_table_field() {
  Field f = object("water_table", water_table_spec(),
                   "Groundwater: a phreatic line and the pore pressure below it. Absent: dry "
                   "ground.");
  f.optional_object = true;
  return f;
}

}  // namespace slopesph::api
