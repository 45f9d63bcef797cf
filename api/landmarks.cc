#include "api/landmarks.h"

#include <limits>

#include "solver/geometry.h"

namespace slopesph::api {

std::vector<std::string> landmark_names() {
  return {"crest", "crest_edge", "toe", "mid_face", "foundation_below_toe"};
}

std::optional<Vec2> landmark_position(const Geometry& geometry, const std::string& name) {
  if (geometry.type == Geometry::Type::polygon) {
    if (geometry.vertices.size() < 3) return std::nullopt;  // rejected: reported already
    if (name == "crest" || name == "crest_edge") return landmarks(geometry).crest;
    return std::nullopt;
  }
  // slope_polygon: (0,0), (W,0), (W,top) crest end, crest edge, toe, (0,toe_y).
  const Polygon p = slope_polygon(geometry.slope);
  const Vec2 crest_end = p[2], crest_edge = p[3], toe = p[4];
  if (name == "crest") return 0.5 * (crest_end + crest_edge);
  if (name == "crest_edge") return crest_edge;
  if (name == "toe") return toe;
  if (name == "mid_face") return 0.5 * (crest_edge + toe);
  if (name == "foundation_below_toe") return Vec2(toe.x(), 0.5 * toe.y());
  return std::nullopt;
}

void place_landmark_monitors(Scenario& scenario, const nlohmann::json& walked,
                             std::vector<FieldError>& errors) {
  const auto output = walked.find("output");
  if (output == walked.end() || !output->contains("monitors")) return;
  const nlohmann::json& monitors = output->at("monitors");
  for (std::size_t i = 0; i < monitors.size() && i < scenario.output.monitors.size(); ++i) {
    const auto landmark = monitors[i].find("landmark");
    if (landmark == monitors[i].end() || !landmark->is_string()) continue;
    const std::string name = landmark->get<std::string>();
    const std::optional<Vec2> point = landmark_position(scenario.geometry, name);
    Monitor& monitor = scenario.output.monitors[i];
    if (!point) {
      const bool rejected = scenario.geometry.type == Geometry::Type::polygon &&
                            scenario.geometry.vertices.size() < 3;
      if (!rejected) {
        errors.push_back({"/output/monitors/" + std::to_string(i) + "/landmark",
                          "a polygon geometry has no " + name +
                              ": it has crest and crest_edge (its highest vertex) only"});
      }
      monitor.position = Vec2::Constant(std::numeric_limits<double>::quiet_NaN());  // unplaced
      continue;
    }
    monitor.position = *point + monitor.position;  // bind_monitors left the offset there
  }
}

}  // namespace slopesph::api
