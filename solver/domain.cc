#include "solver/domain.h"

namespace slopesph {

ModelDomain model_domain(const Polygon& polygon, double spacing) {
  const Lattice lattice = polygon_lattice(polygon, spacing);
  const double left = lattice.origin.x();  // = column_x(0) - dp/2
  const double right = left + static_cast<double>(lattice.columns) * spacing;
  return {{left, right}, lattice.origin.y(), spacing};
}

ModelDomain model_domain(const Scenario& scenario) {
  ModelDomain domain =
      model_domain(soil_polygon(scenario.geometry), scenario.discretization.particle_spacing);
  domain.sides = scenario.discretization.side_boundary;
  return domain;
}

}  // namespace slopesph
