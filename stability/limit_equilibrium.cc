#include "stability/limit_equilibrium.h"

#include <cmath>
#include <cstdio>
#include <functional>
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

  std::vector<SlipMass> masses(const SlipCircle& circle) const {
    return slip_masses(section, circle, slices, minimum_depth);
  }
};

// Of the masses a circle cuts, the one with the least value of a per-mass objective (infinity
// for a mass it rejects); the circle's value is that least one.
using MassObjective = std::function<double(const SlipMass&)>;
struct MassChoice {
  std::optional<SlipMass> mass;
  double value = kInfinity;
};
MassChoice most_critical(const Problem& problem, const SlipCircle& circle,
                         const MassObjective& objective) {
  MassChoice choice;
  for (SlipMass& mass : problem.masses(circle)) {
    const double value = objective(mass);
    if (value < choice.value) choice = {std::move(mass), value};
  }
  return choice;
}

MassObjective factor_of_safety_at(const Problem& problem, const SlipCircle& circle, double kh) {
  return [&problem, circle, kh](const SlipMass& mass) {
    return bishop_factor_of_safety(mass, circle, problem.strength, kh);
  };
}

MassObjective yield_coefficient_of(const Problem& problem, const SlipCircle& circle) {
  return [&problem, circle](const SlipMass& mass) {
    return bishop_yield_coefficient(mass, circle, problem.strength);
  };
}

Problem make_problem(const Scenario& scenario, const LimitEquilibriumOptions& options) {
  Problem problem;
  problem.section = soil_section(scenario.geometry, scenario.water_table);
  problem.region = search_region(problem.section);
  const Material& soil = scenario.materials[0];
  const double g = scenario.gravity_loading.gravity;
  problem.strength = {soil.cohesion_peak, std::tan(soil.friction_angle_peak), soil.density * g,
                      saturated_density(soil) * g, scenario.water_table.water_density * g};
  problem.slices = options.slices;
  problem.minimum_depth = options.minimum_depth_fraction * problem.region.relief;
  return problem;
}

// The circle's critical mass (chosen by `objective`) described, with its factor of safety at kh.
CriticalCircle describe(const Problem& problem, const SlipCircle& circle,
                        const MassObjective& objective, double kh) {
  CriticalCircle critical{circle, Vec2::Zero(), Vec2::Zero(), kInfinity};
  if (const MassChoice choice = most_critical(problem, circle, objective); choice.mass) {
    critical.entry = choice.mass->entry;
    critical.exit = choice.mass->exit;
    critical.factor_of_safety =
        bishop_factor_of_safety(*choice.mass, circle, problem.strength, kh);
    const BoundingBox& box = problem.section.box;
    const double tolerance = kDomainEdgeFraction * (box.max.x() - box.min.x());
    for (const double x : {critical.entry.x(), critical.exit.x()})
      if (x - box.min.x() <= tolerance || box.max.x() - x <= tolerance)
        critical.at_domain_edge = true;
  }
  return critical;
}

SearchResult critical_for(const Problem& problem, const SearchOptions& options, double kh) {
  return find_critical_circle(problem.region, options, [&](const SlipCircle& circle) {
    return most_critical(problem, circle, factor_of_safety_at(problem, circle, kh)).value;
  });
}

SearchResult yield_critical(const Problem& problem, const SearchOptions& options) {
  return find_critical_circle(problem.region, options, [&](const SlipCircle& circle) {
    return most_critical(problem, circle, yield_coefficient_of(problem, circle)).value;
  });
}

std::string format_coefficient(double kh) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", kh);
  return text;
}

// The warning naming every search whose critical circle a side wall holds; none when none is.
std::vector<Warning> domain_edge_warnings(const LimitEquilibriumResult& result) {
  std::vector<std::string> held;
  if (result.critical.at_domain_edge) held.push_back("static");
  for (const PseudoStaticResult& p : result.pseudo_static) {
    if (p.critical.at_domain_edge)
      held.push_back("k_h " + format_coefficient(p.seismic_coefficient));
  }
  if (result.yield_critical.at_domain_edge) held.push_back("k_y");
  if (held.empty()) return {};
  std::string which;
  for (const std::string& name : held) which += (which.empty() ? "" : ", ") + name;
  return {{"critical_circle_at_domain_edge",
           "the critical slip circle (" + which + ") reaches a side wall of the model, which "
           "holds it: these figures are the model's, and a slope whose platform continues beyond "
           "the wall may have a lower factor of safety and k_y; widen the platform "
           "(crest_width_m or toe_width_m) until this warning goes"}};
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
  result.critical =
      describe(problem, statics.circle, factor_of_safety_at(problem, statics.circle, 0.0), 0.0);
  for (const double kh : options.seismic_coefficients) {
    const SearchResult seismic = critical_for(problem, options.search, kh);
    result.trial_circles += seismic.trials;
    result.pseudo_static.push_back(
        {kh, describe(problem, seismic.circle, factor_of_safety_at(problem, seismic.circle, kh),
                      kh)});
  }
  const SearchResult yield = yield_critical(problem, options.search);
  result.trial_circles += yield.trials;
  result.yield_coefficient = yield.value;
  result.yield_critical = describe(problem, yield.circle,
                                   yield_coefficient_of(problem, yield.circle), yield.value);
  result.warnings = domain_edge_warnings(result);
  return result;
}

}  // namespace slopesph::stability
