// Limit equilibrium of a scenario's slope over circular slip surfaces: the static factor of
// safety, the critical circle, pseudo-static factors of safety and the yield coefficient k_y, by
// Bishop's simplified method (bishop.h), and by Spencer's (spencer.h) the static factor of safety
// on Bishop's critical circle and on its own, and k_y.
// Pure functions of the scenario's geometry and peak strength (c, phi), unit weight rho g and
// water table (saturated unit weight below it, the pore pressure of the SPH run's definition at
// each slice's base, solver/pore_pressure.h); the SPH solver is not involved. Reference:
// ../shared/references/validation.md, sections 5, 6, 9.
//
// Circles stay inside the model: a side wall holds the soil in the SPH run (its particles are
// fixed there), so a circle through it is not a mechanism of the modelled slope, and the
// limit-equilibrium answers describe the same body the SPH run does. Where that limits a
// critical circle (a real slope's platform continues level beyond the wall, and its circles
// could reach further back) the result says so: the warning critical_circle_at_domain_edge.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "solver/scenario.h"
#include "solver/summary.h"
#include "stability/circle_search.h"
#include "stability/spencer.h"

namespace slopesph::stability {

struct LimitEquilibriumOptions {
  // Horizontal seismic coefficients for the pseudo-static factors of safety (validation.md 9).
  std::vector<double> seismic_coefficients = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6};
  // Slices per circle. Equal widths between the circle's exit and entry, heights at each slice's
  // middle: the midpoint rule, exact where the ground and the arc are straight; its error, from
  // the ground's corners and the arc's curvature, falls as 1/n^2. On the default slope 40
  // slices give the factor of safety within 0.1 % of 640 slices (tests/stability).
  int slices = 40;
  // Thinner slip masses are not failures worth reporting: on a cohesionless slope the minimum
  // would otherwise be a skin of zero depth (the infinite slope's F = tan(phi)/tan(beta)).
  double minimum_depth_fraction = 0.01;  // of the relief (top minus lowest ground)
  SearchOptions search;
  bool spencer = true;  // Spencer's answers too (two more searches)
  // The most slices all searches together may cut (0: no limit), a bound on the work that does
  // not depend on the machine: the cost of one slice varies little, and the count of slices is
  // what an outline multiplies (a slip mass has a slice boundary at each vertex it spans, and a
  // circle through a comb of teeth cuts a mass in every tooth). Past it analyse() throws
  // WorkBudgetExceeded.
  long max_slices = 0;
  // Called after each search with the searches done and their total (1 + the seismic
  // coefficients + 1, and 2 more with Spencer's), so that a long analysis can show progress.
  std::function<void(int done, int total)> on_search_done;
};

class WorkBudgetExceeded : public std::runtime_error {
 public:
  WorkBudgetExceeded(long budget, int done, int total)
      : std::runtime_error("the limit-equilibrium searches need more than " +
                           std::to_string(budget) + " slices (" + std::to_string(done) + " of " +
                           std::to_string(total) + " searches done)"),
        max_slices(budget), searches_done(done), searches(total) {}
  long max_slices;
  int searches_done, searches;
};

struct CriticalCircle {
  SlipCircle circle;
  Vec2 entry, exit;         // m: where it leaves the ground, behind the crest and at the toe side
  double factor_of_safety;  // at the seismic coefficient it was found for
  // Its mass reaches a side wall of the model (kDomainEdgeTolerance): the search kept it inside
  // the model, so the wall, not the soil, may be what limits it.
  bool at_domain_edge = false;
};

// How near (as a fraction of the section's width) a critical mass's entry or exit must come
// to a side wall to count as held by it: the search converges to 1 mm, so a circle the wall
// stops sits within millimetres of the wall's top corner.
constexpr double kDomainEdgeFraction = 0.002;

struct PseudoStaticResult {
  double seismic_coefficient;  // kh, -
  CriticalCircle critical;
};

// A critical circle by Spencer's method: the search of circle_search.h with Spencer's objective
// (F, or the k at F = 1), a circle whose iteration does not converge counting as inadmissible.
struct SpencerCritical {
  SpencerSolution solution;  // converged false: no trial circle converged (failure says so)
  CriticalCircle critical;   // factor_of_safety: Spencer's (1 for the k_y circle)
};

struct SpencerAnswers {
  bool computed = false;             // options.spencer
  SpencerSolution on_bishop_circle;  // on the mass of Bishop's static critical circle
  SpencerCritical critical;          // static
  SpencerCritical yield;             // k_y: yield.solution.seismic_coefficient
};

struct LimitEquilibriumResult {
  std::string method = "bishop_simplified";
  int slices = 0;
  bool found = false;  // false: no admissible circle (then the figures below are meaningless)
  CriticalCircle critical;  // static (kh = 0)
  std::vector<PseudoStaticResult> pseudo_static;
  // k_y: the smallest kh at which some circle's factor of safety is 1, and that circle. Each
  // circle's F falls monotonically with kh, so the kh where the minimum over circles of F(kh)
  // reaches 1 is the minimum over circles of each circle's own k at F = 1, found by one search.
  // Negative when the slope fails under gravity alone.
  double yield_coefficient = 0.0;
  CriticalCircle yield_critical;
  SpencerAnswers spencer;
  long trial_circles = 0;  // every circle evaluated, over all searches
  long slices_cut = 0;     // every slice of every slip mass of those circles
  // critical_circle_at_domain_edge when any critical circle above is at a side wall.
  std::vector<Warning> warnings;
};

// What a reader of Spencer's answers must know: spencer_off_bishop_circle when his method has no
// solution on Bishop's critical circle (his least F is then over other circles, above Bishop's
// `bishop_factor`), spencer_not_converged naming each absent answer and why; none when neither.
std::vector<Warning> spencer_warnings(const SpencerAnswers& spencer, double bishop_factor);

// One soil (scenario.materials): throws std::invalid_argument for layered ground, and
// WorkBudgetExceeded past options.max_slices.
LimitEquilibriumResult analyse(const Scenario& scenario, const LimitEquilibriumOptions& options);

}  // namespace slopesph::stability
