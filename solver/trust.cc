#include "solver/trust.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "solver/domain.h"
#include "solver/ground_motion.h"
#include "solver/model_warnings.h"
#include "solver/pore_pressure.h"

namespace slopesph {

EnergyBudget energy_budget(const Energies& start, const Energies& now, double loading_damping) {
  EnergyBudget b;
  b.artificial_stress_work = now.artificial_stress_work - start.artificial_stress_work;
  b.base_dashpot_work = now.base_dashpot_work - start.base_dashpot_work;
  b.work_in = (now.gravity_work - start.gravity_work) + (now.base_work - start.base_work) +
              b.artificial_stress_work + (now.boundary_work - start.boundary_work) +
              (now.pore_pressure_work - start.pore_pressure_work) +
              (now.side_dashpot_work - start.side_dashpot_work) +
              (now.side_stress_work - start.side_stress_work) +
              b.base_dashpot_work;
  b.stored = (now.kinetic + now.strain) - (start.kinetic + start.strain);
  b.dissipated = (now.rayleigh - start.rayleigh) + (now.viscosity - start.viscosity) +
                 (now.plastic - start.plastic);
  b.loading_damping = loading_damping;
  return b;
}

void BalanceTracker::add(const Energies& now) {
  const EnergyBudget b = energy_budget(state_.start, now, 0.0);
  State& s = state_;
  s.largest_residual = std::max(s.largest_residual, std::abs(b.work_in - b.stored - b.dissipated));
  s.largest_scale =
      std::max({s.largest_scale, std::abs(b.work_in), std::abs(b.stored) + b.dissipated});
}

double BalanceTracker::error() const {
  const Energies& start = state_.start;
  const double scale = std::max(state_.largest_scale, 1e-6 * (start.kinetic + start.strain));
  return scale > 0.0 ? state_.largest_residual / scale : 0.0;
}

namespace {

std::string percent(double fraction) {
  std::ostringstream s;
  s.precision(3);
  s << 100.0 * fraction << " %";
  return s.str();
}

std::string metres(double length) {
  std::ostringstream s;
  s.precision(3);
  s << length << " m";
  return s.str();
}

// Warn when the slip surface comes closer than this many particle spacings to a side wall: the
// roller wall, not the soil, then bounds the sliding mass (issue item 6).
constexpr double kWallClearanceSpacings = 2.0;

// Says how close the slip surface comes to each wall it nears, and what to widen there; empty
// when it nears none but free-field sides whose level ground fails (free_field_failed says it).
std::string slip_surface_at_wall(const Summary& s, const Scenario& scenario) {
  const ModelDomain domain = model_domain(scenario);
  double low = INFINITY, high = -INFINITY;
  for (const Vec2& x : s.slip_surface) low = std::min(low, x.x()), high = std::max(high, x.x());
  struct Side {
    const char* name;
    double wall;       // m, x of the wall
    double clearance;  // m
    const char* platform;
  };
  const Side sides[] = {{"left", domain.walls.left, std::max(0.0, low - domain.walls.left),
                         "the toe platform (geometry.toe_width_m)"},
                        {"right", domain.walls.right, std::max(0.0, domain.walls.right - high),
                         "the crest platform (geometry.crest_width_m)"}};
  const bool free_field = scenario.discretization.side_boundary == SideBoundary::free_field;
  std::string where, widen;
  for (int index = 0; index < 2; ++index) {
    const Side& side = sides[index];
    if (!(side.clearance < kWallClearanceSpacings * domain.spacing)) continue;
    if (free_field && !s.free_field_failure[index].empty()) continue;  // it runs on into it
    const std::string wall = std::string(side.name) + " side wall at x = " + metres(side.wall);
    std::ostringstream spacings;
    spacings.precision(2);
    spacings << side.clearance / domain.spacing;
    where += (where.empty() ? "" : " and ") +
             (side.clearance > 0.0 ? "comes within " + metres(side.clearance) + " (" +
                                         spacings.str() + " particle spacings) of the " + wall
                                   : "runs into the " + wall);
    widen += (widen.empty() ? "widen " : " and ") + std::string(side.platform);
  }
  if (where.empty()) return where;
  if (scenario.geometry.type != Geometry::Type::slope) widen = "extend the model on that side";
  const bool rollers = scenario.discretization.side_boundary == SideBoundary::roller;
  return "the slip surface " + where +
         ": the domain, not the soil, may set the failure mechanism and its displacements; " +
         widen + " and run again" +
         (rollers ? "; where the band reaches the wall at any width, the ground beside the "
                    "slope fails too, and on roller walls the figures depend on where the wall "
                    "is: give the sides free-field boundaries (discretization.side_boundary "
                    "\"free_field\"), with which they do not"
                  : "") +
         " (docs/validation.md, walls and the mechanism)";
}

// Names each side whose free-field column failed and where: the motion exceeds what level ground
// of this soil carries (the failure the roller walls of a wider box cannot free the slope of).
// With free-field sides the model's ground fails with it; beside rollers the column is watched
// only (free_field.h), and the walls hold the model's ground up.
std::string free_field_failed(const Summary& s, const Scenario& scenario) {
  const char* names[] = {"left", "right"};
  std::string where;
  for (int side = 0; side < 2; ++side) {
    const HeightRange& failed = s.free_field_failure[side];
    if (failed.empty()) continue;
    std::ostringstream span;
    span.precision(3);
    span << "from y = " << failed.bottom << " to " << failed.top << " m";
    where += (where.empty() ? "the " : " and the ") + std::string(names[side]) + " one " +
             span.str();
  }
  const std::string failed = "reached its strength, " + where +
                             ". Level ground that fails shears on horizontal planes as far as it "
                             "extends: the ground fails well beyond the slope, ";
  if (scenario.discretization.side_boundary == SideBoundary::free_field)
    return "the level ground beside the model fails under this motion: the free-field column "
           "(the ground beyond a free-field side, taken as level) " + failed +
           "a slip surface that reaches that side runs on into it instead of ending against a "
           "wall, and the slope's figures are those of a failing site (docs/validation.md, walls "
           "and the mechanism)";
  return "the level ground beside the model would fail under this motion: a free-field column "
         "of the soil at a side wall, run beside the model under the same base motion, " +
         failed + "but the roller walls hold the model's ground up, so the displacements near "
         "that side depend on where the wall is; give the sides free-field boundaries "
         "(discretization.side_boundary \"free_field\") to let it fail as level ground does "
         "(docs/validation.md, walls and the mechanism)";
}

// Whether the base moves at all during the shaking stage (a stage of no motion, as the
// at-rest checks run, is no shaking).
bool shakes(const GroundMotion& m) {
  if (!(shaking_duration(m) > 0.0)) return false;
  switch (m.type) {
    case GroundMotion::Type::none:
      return false;
    case GroundMotion::Type::sine:
      return m.amplitude != 0.0;
    case GroundMotion::Type::record:
      return std::any_of(m.acceleration.begin(), m.acceleration.end(),
                         [](double a) { return a != 0.0; });
  }
  return false;
}

// The pore pressure below a water table is a given drained field (pore_pressure.h): shaking
// generates no excess pore pressure, so the effective stress of a loose saturated soil, and its
// strength, do not fall as they would (cyclic mobility, liquefaction).
std::string drained_under_shaking() {
  return "the pore pressures below the water table stay the drained (hydrostatic or seepage) "
         "field under shaking: no excess pore pressure is generated, so where the saturated "
         "soil is loose or contractive (it would lose strength as the pore pressure builds up, "
         "up to liquefaction) the displacements are underestimated; the run holds for dense "
         "or dilative soils and for drained strength parameters (docs/validation.md, "
         "groundwater)";
}

}  // namespace

std::vector<Warning> trust_warnings(const Summary& s, const Scenario& scenario,
                                    std::size_t soil_particles) {
  std::vector<Warning> warnings;
  const EnergyBudget& e = s.energy;
  if (!(e.balance_error <= kEnergyWarningError))  // NaN warns too
    warnings.push_back({"energy_balance",
                        "the energy budget misses by " + percent(e.balance_error) +
                            " of the energy that moved (work in " + std::to_string(e.work_in) +
                            " J/m against " + std::to_string(e.stored + e.dissipated) +
                            " J/m stored and dissipated): the time step or the spacing is too "
                            "coarse for this motion, or the run is near instability"});
  const double physical_work = std::abs(e.work_in);
  const double artificial = std::abs(e.artificial_stress_work);
  if (scenario.artificial_stress.enabled && physical_work > 0.0 &&
      artificial > kArtificialWorkShare * physical_work)
    warnings.push_back({"artificial_stress_work",
                        "the artificial stress (a numerical device against tensile instability) "
                        "did " + percent(artificial / physical_work) +
                            " of the work put in: the results depend on it"});
  const double particle_steps =
      static_cast<double>(s.steps) * static_cast<double>(soil_particles);
  if (particle_steps > 0.0 &&
      static_cast<double>(s.csph_fallbacks) > kFallbackShare * particle_steps)
    warnings.push_back({"csph_fallbacks",
                        std::to_string(s.csph_fallbacks) +
                            " particle-steps used the uncorrected SPH gradient (isolated or "
                            "one-sided particles, e.g. debris): gradients there are less "
                            "accurate"});
  if (s.gravity.kinetic_energy_ratio > kEquilibriumRatio)
    warnings.push_back({"gravity_equilibrium",
                        "gravity loading ended with kinetic energy " +
                            percent(s.gravity.kinetic_energy_ratio) +
                            " of the work of gravity: the initial stress is not in "
                            "equilibrium; lengthen gravity_loading.duration_s"});
  const double dp = scenario.discretization.particle_spacing;
  if (!s.slip_surface.empty() && s.slip_surface_wall_clearance < kWallClearanceSpacings * dp) {
    std::string at_wall = slip_surface_at_wall(s, scenario);
    if (!at_wall.empty()) warnings.push_back({"slip_surface_at_wall", std::move(at_wall)});
  }
  if (!s.free_field_failure[0].empty() || !s.free_field_failure[1].empty())
    warnings.push_back({"free_field_failed", free_field_failed(s, scenario)});
  if (has_water_table(scenario) && shakes(scenario.ground_motion))
    warnings.push_back({"pore_pressure_drained", drained_under_shaking()});
  for (Warning& warning : model_warnings(scenario)) warnings.push_back(std::move(warning));
  return warnings;
}

}  // namespace slopesph
