#include "stability/limit_equilibrium.h"

#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include "stability/bishop.h"

namespace slopesph::stability {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// What every search over this scenario shares.
struct Problem {
  SoilSection section;
  SearchRegion region;
  Strength strength;
  int slices;
  double minimum_depth;  // m

  std::optional<SlipMass> mass(const SlipCircle& circle) const {
    return slice_slip_mass(section, circle, slices, minimum_depth);
  }
};

Problem make_problem(const Scenario& scenario, const LimitEquilibriumOptions& options) {
  Problem problem;
  problem.section = soil_section(scenario.geometry);
  problem.region = search_region(problem.section);
  const Material& soil = scenario.materials[0];
  problem.strength = {soil.cohesion_peak, std::tan(soil.friction_angle_peak),
                      soil.density * scenario.gravity_loading.gravity};
  problem.slices = options.slices;
  problem.minimum_depth = options.minimum_depth_fraction * problem.region.relief;
  return problem;
}

CriticalCircle describe(const Problem& problem, const SearchResult& found, double kh) {
  CriticalCircle critical{found.circle, Vec2::Zero(), Vec2::Zero(), kInfinity};
  if (const std::optional<SlipMass> mass = problem.mass(found.circle)) {
    critical.entry = mass->entry;
    critical.exit = mass->exit;
    critical.factor_of_safety = bishop_factor_of_safety(*mass, found.circle, problem.strength, kh);
  }
  return critical;
}

SearchResult critical_for(const Problem& problem, const SearchOptions& options, double kh) {
  return find_critical_circle(problem.region, options, [&](const SlipCircle& circle) {
    const std::optional<SlipMass> mass = problem.mass(circle);
    return mass ? bishop_factor_of_safety(*mass, circle, problem.strength, kh) : kInfinity;
  });
}

SearchResult yield_critical(const Problem& problem, const SearchOptions& options) {
  return find_critical_circle(problem.region, options, [&](const SlipCircle& circle) {
    const std::optional<SlipMass> mass = problem.mass(circle);
    return mass ? bishop_yield_coefficient(*mass, circle, problem.strength) : kInfinity;
  });
}

}  // namespace

LimitEquilibriumResult analyse(const Scenario& scenario, const LimitEquilibriumOptions& options) {
  if (scenario.materials.size() != 1)  // slices of one unit weight and one strength (bishop.h)
    throw std::invalid_argument("limit equilibrium covers one soil; this scenario has " +
                                std::to_string(scenario.materials.size()) + " materials");
  const Problem problem = make_problem(scenario, options);
  LimitEquilibriumResult result;
  result.slices = options.slices;
  const SearchResult statics = critical_for(problem, options.search, 0.0);
  result.trial_circles += statics.trials;
  result.found = std::isfinite(statics.value);
  if (!result.found) return result;
  result.critical = describe(problem, statics, 0.0);
  for (const double kh : options.seismic_coefficients) {
    const SearchResult seismic = critical_for(problem, options.search, kh);
    result.trial_circles += seismic.trials;
    result.pseudo_static.push_back({kh, describe(problem, seismic, kh)});
  }
  const SearchResult yield = yield_critical(problem, options.search);
  result.trial_circles += yield.trials;
  result.yield_coefficient = yield.value;
  result.yield_critical = describe(problem, yield, yield.value);
  return result;
}

}  // namespace slopesph::stability
