#include "solver/particles.h"

#include <cmath>
#include <limits>

#include "solver/domain.h"
#include "solver/geometry.h"
#include "solver/materials.h"
#include "solver/pore_pressure.h"

namespace slopesph {

namespace {

void resize_state(Particles& p, std::size_t n) {
  p.velocity.assign(n, Vec2::Zero());
  p.acceleration.assign(n, Vec2::Zero());
  p.internal_acceleration.assign(n, Vec2::Zero());
  p.displacement.assign(n, Vec2::Zero());
  p.stress.assign(n, Stress{});
  p.pore_pressure.assign(n, 0.0);
  p.artificial_stress.assign(n, Stress{});
  p.correction.assign(n, GradientCorrection{});
  p.plastic_strain.assign(n, 0.0);
  p.plastic_history.assign(n, 0.0);
  p.failed.assign(n, 0);
  p.side_fixed.assign(n, 0);
}

// Soil: the material where it starts (materials.h). Base: that of the nearest soil particle, whose
// stress its own continues (boundaries.h); a few base rows against the whole soil, once per run.
void assign_materials(Particles& p, const Scenario& scenario) {
  p.material.assign(p.real, 0);
  if (scenario.materials.size() == 1) return;
  for (std::size_t i = 0; i < p.soil; ++i) p.material[i] = material_at(scenario, p.position[i]);
  for (std::size_t b = p.soil; b < p.real; ++b) {
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < p.soil; ++i) {
      const double d2 = (p.position[i] - p.position[b]).squaredNorm();
      if (d2 < nearest) nearest = d2, p.material[b] = p.material[i];
    }
  }
}

}  // namespace

Particles build_particles(const Scenario& scenario) {
  const double dp = scenario.discretization.particle_spacing;
  const Polygon polygon = soil_polygon(scenario.geometry);
  const std::vector<Vec2> soil = fill_lattice(polygon, dp);
  const std::vector<Vec2> base = base_lattice(polygon, dp, scenario.discretization.boundary_layers);

  Particles p;
  p.soil = soil.size();
  p.real = soil.size() + base.size();
  p.position = soil;
  p.position.insert(p.position.end(), base.begin(), base.end());
  resize_state(p, p.real);
  assign_materials(p, scenario);
  p.density.resize(p.real);
  p.mass.resize(p.real);
  for (std::size_t i = 0; i < p.real; ++i) {
    // Saturated below the water table, where the particle starts (pore_pressure.h).
    p.density[i] =
        density_at_start(scenario.materials[p.material[i]], scenario.water_table, p.position[i]);
    p.mass[i] = p.density[i] * dp * dp;
    p.correction[i] = uncorrected();
  }

  // The lattice column next to each side wall keeps its horizontal displacement fixed: the first
  // and last columns of the lattice, whose outer edges the walls are (domain.h).
  // Free-field sides are rollers until shaking begins (free_field.h).
  p.mirror_ghosts = scenario.discretization.side_boundary != SideBoundary::periodic;
  if (!p.mirror_ghosts) return p;  // periodic sides constrain nothing
  const ModelDomain domain = model_domain(polygon, dp);
  for (std::size_t i = 0; i < p.soil; ++i)
    p.side_fixed[i] = on_side_column(domain, p.position[i].x()) ? 1 : 0;
  return p;
}

ParticleTable particle_table(const Particles& p, const Scenario& scenario) {
  ParticleTable table;
  table.initial_position.assign(p.position.begin(), p.position.begin() + static_cast<long>(p.real));
  table.kind.assign(p.real, ParticleKind::soil);
  for (std::size_t i = p.soil; i < p.real; ++i) table.kind[i] = ParticleKind::boundary;
  table.material.assign(p.material.begin(), p.material.end());
  for (const Material& m : scenario.materials) table.material_names.push_back(m.name);
  table.spacing = scenario.discretization.particle_spacing;
  table.smoothing_length =
      scenario.discretization.particle_spacing * scenario.discretization.smoothing_length_ratio;
  return table;
}

void resize_particles(Particles& p, std::size_t n) {
  p.position.resize(n, Vec2::Zero());
  p.velocity.resize(n, Vec2::Zero());
  p.acceleration.resize(n, Vec2::Zero());
  p.internal_acceleration.resize(n, Vec2::Zero());
  p.displacement.resize(n, Vec2::Zero());
  p.density.resize(n);
  p.mass.resize(n);
  p.stress.resize(n);
  p.pore_pressure.resize(n);
  p.artificial_stress.resize(n);
  p.correction.resize(n);
  p.plastic_strain.resize(n);
  p.plastic_history.resize(n);
  p.failed.resize(n);
  p.side_fixed.resize(n);
}

}  // namespace slopesph
