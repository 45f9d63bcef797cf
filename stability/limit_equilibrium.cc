#include "stability/limit_equilibrium.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "stability/bishop.h"

namespace slopesph::stability {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The work of one analyse(): the slices cut so far against options.max_slices, and the searches.
struct WorkCount {
  long slices = 0;
  long max_slices = 0;  // 0: no limit
  int searches_done = 0, searches = 0;
  std::function<void(int, int)> on_search_done;

  void search_done() {
    ++searches_done;
    if (on_search_done) on_search_done(searches_done, searches);
  }
};

// What every search over this scenario shares.
struct Problem {
  SoilSection section;
  SearchRegion region;
  Strength strength;
  int slices;
  double minimum_depth;  // m
  WorkCount* work;       // analyse()'s, counted by every circle of every search

  std::vector<SlipMass> masses(const SlipCircle& circle) const {
    std::vector<SlipMass> cut = slip_masses(section, circle, slices, minimum_depth);
    for (const SlipMass& mass : cut) work->slices += static_cast<long>(mass.slices.size());
    if (work->max_slices > 0 && work->slices > work->max_slices)
      throw WorkBudgetExceeded(work->max_slices, work->searches_done, work->searches);
    return cut;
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

Problem make_problem(const Scenario& scenario, const LimitEquilibriumOptions& options,
                     WorkCount& work) {
  Problem problem;
  problem.work = &work;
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

// The circle with its mass's ends and whether a side wall holds them; factor_of_safety unset.
CriticalCircle locate(const Problem& problem, const SlipCircle& circle, const SlipMass& mass) {
  CriticalCircle critical{circle, mass.entry, mass.exit, kInfinity};
  const BoundingBox& box = problem.section.box;
  const double tolerance = kDomainEdgeFraction * (box.max.x() - box.min.x());
  for (const double x : {critical.entry.x(), critical.exit.x()})
    if (x - box.min.x() <= tolerance || box.max.x() - x <= tolerance)
      critical.at_domain_edge = true;
  return critical;
}

// The circle's critical mass (chosen by `objective`) described, with its factor of safety at kh.
CriticalCircle describe(const Problem& problem, const SlipCircle& circle,
                        const MassObjective& objective, double kh) {
  const MassChoice choice = most_critical(problem, circle, objective);
  if (!choice.mass) return {circle, Vec2::Zero(), Vec2::Zero(), kInfinity};
  CriticalCircle critical = locate(problem, circle, *choice.mass);
  critical.factor_of_safety = bishop_factor_of_safety(*choice.mass, circle, problem.strength, kh);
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

// Spencer's method on one mass: a solution, and the value a search minimises (infinity where
// it does not converge).
using SpencerSolver =
    std::function<SpencerSolution(const SlipMass&, const SlipCircle&, bool scan)>;
using SpencerValue = double (*)(const SpencerSolution&);
double spencer_factor(const SpencerSolution& s) {
  return s.converged ? s.factor_of_safety : kInfinity;
}
double spencer_yield(const SpencerSolution& s) {
  return s.converged ? s.seismic_coefficient : kInfinity;
}

SpencerCritical spencer_critical(const Problem& problem, const SearchOptions& options,
                                 const SpencerSolver& solve, SpencerValue value, long& trials) {
  auto objective_of = [&](const SlipCircle& circle) -> MassObjective {
    return [&, circle](const SlipMass& mass) { return value(solve(mass, circle, false)); };
  };
  const SearchResult search = find_critical_circle(
      problem.region, options,
      [&](const SlipCircle& c) { return most_critical(problem, c, objective_of(c)).value; });
  trials += search.trials;
  problem.work->search_done();
  SpencerCritical result;
  const MassChoice choice = most_critical(problem, search.circle, objective_of(search.circle));
  if (!std::isfinite(search.value) || !choice.mass) {
    result.solution.failure = "Spencer's iteration converged on none of the " +
                              std::to_string(search.trials) + " trial circles";
    return result;
  }
  result.solution = solve(*choice.mass, search.circle, true);
  result.critical = locate(problem, search.circle, *choice.mass);
  result.critical.factor_of_safety = result.solution.factor_of_safety;
  return result;
}

SpencerAnswers spencer_answers(const Problem& problem, const SearchOptions& options,
                               const SlipCircle& bishop_circle, long& trials) {
  SpencerAnswers answers;
  answers.computed = true;
  const SpencerSolver factor = [&problem](const SlipMass& mass, const SlipCircle& circle,
                                          bool scan) {
    return spencer_factor_of_safety(mass, circle, problem.strength, 0.0, scan);
  };
  const SpencerSolver yield = [&problem](const SlipMass& mass, const SlipCircle& circle,
                                         bool scan) {
    return spencer_yield_coefficient(mass, circle, problem.strength, scan);
  };
  const MassChoice bishop_mass =
      most_critical(problem, bishop_circle, factor_of_safety_at(problem, bishop_circle, 0.0));
  if (bishop_mass.mass) {
    answers.on_bishop_circle = factor(*bishop_mass.mass, bishop_circle, true);
  } else {  // not reached: Bishop's search returns a circle with a mass
    answers.on_bishop_circle.failure = "Bishop's critical circle cuts no slip mass";
  }
  answers.critical = spencer_critical(problem, options, factor, spencer_factor, trials);
  answers.yield = spencer_critical(problem, options, yield, spencer_yield, trials);
  return answers;
}

}  // namespace

std::vector<Warning> spencer_warnings(const SpencerAnswers& spencer, double bishop_factor) {
  if (!spencer.computed) return {};
  std::vector<Warning> warnings;
  const SpencerSolution& statics = spencer.critical.solution;
  if (!spencer.on_bishop_circle.converged && statics.converged) {
    char comparison[128];
    std::snprintf(comparison, sizeof comparison, "%.4g against Bishop's %.4g, %+.1f %%",
                  statics.factor_of_safety, bishop_factor,
                  100.0 * (statics.factor_of_safety / bishop_factor - 1.0));
    warnings.push_back(
        {"spencer_off_bishop_circle",
         "Spencer's method has no solution on Bishop's critical circle (" +
             spencer.on_bishop_circle.failure + "): parallel side forces cannot hold that mass, "
             "so Spencer's factor of safety is the least over the circles they can hold (" +
             comparison + "), not a second opinion on Bishop's mechanism; Bishop's figures "
             "stand (docs/validation.md, \"Spencer's method\")"});
  }
  std::string absent;
  if (!statics.converged) absent = "critical circle: " + statics.failure;
  if (!spencer.yield.solution.converged)
    absent += std::string(absent.empty() ? "" : "; ") + "k_y: " + spencer.yield.solution.failure;
  if (!absent.empty()) {
    warnings.push_back({"spencer_not_converged",
                        "Spencer's method has no solution for some answers, which are therefore "
                        "absent (" + absent + "); Bishop's figures stand"});
  }
  return warnings;
}

namespace {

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
  if (result.spencer.critical.solution.converged && result.spencer.critical.critical.at_domain_edge)
    held.push_back("Spencer F");
  if (result.spencer.yield.solution.converged && result.spencer.yield.critical.at_domain_edge)
    held.push_back("Spencer k_y");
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
  const int searches = static_cast<int>(options.seismic_coefficients.size()) + 2 +
                       (options.spencer ? 2 : 0);
  WorkCount work{0, options.max_slices, 0, searches, options.on_search_done};
  const Problem problem = make_problem(scenario, options, work);
  LimitEquilibriumResult result;
  result.slices = options.slices;
  const SearchResult statics = critical_for(problem, options.search, 0.0);
  result.trial_circles += statics.trials;
  work.search_done();
  result.found = std::isfinite(statics.value);
  if (!result.found) {
    result.slices_cut = work.slices;
    return result;
  }
  result.critical =
      describe(problem, statics.circle, factor_of_safety_at(problem, statics.circle, 0.0), 0.0);
  for (const double kh : options.seismic_coefficients) {
    const SearchResult seismic = critical_for(problem, options.search, kh);
    result.trial_circles += seismic.trials;
    work.search_done();
    result.pseudo_static.push_back(
        {kh, describe(problem, seismic.circle, factor_of_safety_at(problem, seismic.circle, kh),
                      kh)});
  }
  const SearchResult yield = yield_critical(problem, options.search);
  result.trial_circles += yield.trials;
  work.search_done();
  result.yield_coefficient = yield.value;
  result.yield_critical = describe(problem, yield.circle,
                                   yield_coefficient_of(problem, yield.circle), yield.value);
  if (options.spencer)
    result.spencer = spencer_answers(problem, options.search, statics.circle, result.trial_circles);
  result.warnings = domain_edge_warnings(result);
  result.slices_cut = work.slices;
  return result;
}

}  // namespace slopesph::stability
