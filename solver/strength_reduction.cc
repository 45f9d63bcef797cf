#include "solver/strength_reduction.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "solver/geometry.h"
#include "solver/ground_motion.h"
#include "solver/model_warnings.h"
#include "solver/simulation_impl.h"
#include "solver/summary_builder.h"

namespace slopesph {

namespace {

constexpr long kProgressEverySteps = 20;

// Where a trial stands, for the progress reports: its number, factor and the time before it.
struct TrialClock {
  int number = 1;
  double factor = 1.0;
  double before = 0.0;     // s simulated by the trials before this one
  long steps_before = 0;   // and their steps: the progress's step counts the whole run
};

std::size_t crest_particle(const std::vector<Vec2>& start, const Geometry& geometry) {
  const Vec2 crest = landmarks(geometry).crest;
  std::size_t best = 0;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < start.size(); ++i) {
    const double d2 = (start[i] - crest).squaredNorm();
    if (d2 < best_d2) best_d2 = d2, best = i;
  }
  return best;
}

TrialState capture(const Particles& p, std::vector<Vec2> start) {
  const auto n = static_cast<long>(p.real);
  TrialState s;
  s.start = std::move(start);
  s.position.assign(p.position.begin(), p.position.begin() + n);
  s.velocity.assign(p.velocity.begin(), p.velocity.begin() + n);
  s.displacement.assign(p.displacement.begin(), p.displacement.begin() + n);
  s.stress.assign(p.stress.begin(), p.stress.begin() + n);
  s.plastic_strain.assign(p.plastic_strain.begin(), p.plastic_strain.begin() + n);
  s.failed.assign(p.failed.begin(), p.failed.begin() + n);
  s.pore_pressure.assign(p.pore_pressure.begin(), p.pore_pressure.begin() + n);
  return s;
}

// One trial run to its end, or until it diverges.
struct TrialRun {
  StrengthTrial trial;
  Summary summary;
  TrialState state;
};

// The gravity ramp (seed eqs. 18-19) then the hold at full gravity, with the loading damping
// throughout; the crest's displacement is read when the ramp ends and when the hold ends.
TrialRun run_trial(const Scenario& scenario, const RunOptions& options, Observer& observer,
                   const CancelToken& cancel, Progress& progress, const TrialClock& clock) {
  const GravityLoading& loading = scenario.gravity_loading;
  const double ramp = loading.duration, end = ramp + scenario.strength_reduction.hold;
  Scenario reduced = scenario;
  for (Material& soil : reduced.materials) soil = reduced_strength(soil, clock.factor);
  SimulationImpl sim(reduced, options);
  const Particles& p = sim.particles();
  std::vector<Vec2> start(p.position.begin(), p.position.begin() + static_cast<long>(p.soil));
  const std::size_t crest = crest_particle(start, scenario.geometry);

  TrialRun run;
  run.trial.factor = clock.factor;
  progress.trial = clock.number;
  progress.trial_factor = clock.factor;
  Vec2 at_ramp_end = Vec2::Zero();
  bool ramp_done = ramp <= 0.0;
  double t = 0.0;
  try {
    sim.evaluate(sim.stable_step(false), gravity_forcing(loading, 0.0, 0.0));
    while (t < end) {
      if (cancel.cancelled()) throw Cancelled();
      const double stop = ramp_done ? end : ramp;  // the ramp's end is stepped onto exactly
      const double dt = std::min(sim.stable_step(false), stop - t);
      sim.step(dt, gravity_forcing(loading, t, dt));
      t = t + dt >= stop ? stop : t + dt;
      if (!ramp_done && t >= ramp) ramp_done = true, at_ramp_end = p.displacement[crest];
      if (sim.steps() % kProgressEverySteps == 0 || t >= end) {
        progress.time = clock.before + t;
        progress.stage_time = t;
        progress.step = clock.steps_before + sim.steps();
        progress.time_step = dt;
        observer.on_progress(progress);
      }
    }
  } catch (const SimulationFailure&) {
    run.trial.outcome = StrengthTrial::Outcome::diverged;
  }
  const Vec2 u = p.displacement[crest];
  run.trial.hold_displacement = ramp_done ? (u - at_ramp_end).norm() : 0.0;
  run.trial.crest_displacement = u.norm();
  run.trial.steps = sim.steps();
  if (run.trial.outcome == StrengthTrial::Outcome::diverged) return run;
  const bool moved = run.trial.hold_displacement > scenario.strength_reduction.failure_displacement;
  run.trial.outcome = moved ? StrengthTrial::Outcome::failed : StrengthTrial::Outcome::stood;
  run.summary = summarize(p, reduced, start, 0.0);
  run.trial.max_plastic_strain = run.summary.max_plastic_strain;
  if (moved) run.state = capture(p, std::move(start));
  return run;
}

// Records `run` in `result`: the bracket it narrows, and the mechanism when it is the failing
// trial nearest the limit state so far.
void record(StrengthReductionResult& result, TrialRun&& run) {
  StrengthReductionAnswer& answer = result.answer;
  const StrengthTrial& trial = run.trial;
  if (!trial.failed()) {
    if (!(trial.factor <= answer.stable_factor)) answer.stable_factor = trial.factor;
  } else if (!(trial.factor >= answer.failed_factor)) {
    answer.failed_factor = trial.factor;
    result.has_mechanism = trial.outcome == StrengthTrial::Outcome::failed;
    result.mechanism = result.has_mechanism ? std::move(run.summary) : Summary{};
    result.mechanism_state = std::move(run.state);
  }
  answer.trials.push_back(trial);
}

std::string format_factor(double f) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", f);
  return text;
}

// What a reader must know before using the answer: a range that did not bracket it, a mechanism
// that could not be drawn.
std::vector<Warning> search_warnings(const StrengthReductionResult& r, const StrengthReduction& s) {
  std::vector<Warning> warnings;
  const StrengthReductionAnswer& a = r.answer;
  if (!a.bracketed) {
    const bool low_failed = !a.trials.empty() && a.trials.front().failed();
    warnings.push_back(
        {"strength_reduction_not_bracketed",
         low_failed ? "the trial at lowest_factor " + format_factor(s.lowest_factor) +
                          " failed: the factor of safety is below it (or the slope does not "
                          "stand under gravity); no factor of safety is given"
                    : "the trial at highest_factor " + format_factor(s.highest_factor) +
                          " stood: the factor of safety is above it; no factor of safety is "
                          "given"});
  }
  if (a.trials.size() > 0 && std::isfinite(a.failed_factor) && !r.has_mechanism)
    warnings.push_back({"strength_reduction_no_mechanism",
                        "the failing trial nearest the limit state (F = " +
                            format_factor(a.failed_factor) +
                            ") diverged: the failure mechanism (slip surface, sheared soil) is "
                            "not given"});
  return warnings;
}

// The summary of the run: the mechanism's figures, the answer and its warnings.
void finish(StrengthReductionResult& result, const StrengthReduction& settings) {
  Summary& summary = result.mechanism;
  summary.strength_reduction = result.answer;
  summary.strength_reduction.present = true;
  summary.steps = 0;
  for (const StrengthTrial& trial : result.answer.trials) summary.steps += trial.steps;
  summary.simulated_time = 0.0;  // no shaking
  summary.warnings = search_warnings(result, settings);
}

}  // namespace

const char* outcome_name(StrengthTrial::Outcome outcome) {
  switch (outcome) {
    case StrengthTrial::Outcome::stood:
      return "stood";
    case StrengthTrial::Outcome::failed:
      return "failed";
    case StrengthTrial::Outcome::diverged:
      return "diverged";
  }
  return "stood";
}

Material reduced_strength(const Material& m, double factor) {
  Material r = m;
  const auto reduce_friction = [&](double phi) { return std::atan(std::tan(phi) / factor); };
  r.cohesion_peak = m.cohesion_peak / factor;
  r.cohesion_residual = m.cohesion_residual / factor;
  r.friction_angle_peak = reduce_friction(m.friction_angle_peak);
  r.friction_angle_residual = reduce_friction(m.friction_angle_residual);
  r.tensile_strength = m.tensile_strength / factor;  // infinity stays infinity
  return r;
}

StrengthTrial run_strength_trial(const Scenario& scenario, double factor, const RunOptions& options,
                                 const CancelToken& cancel) {
  Observer quiet;
  Progress progress;
  return run_trial(scenario, options, quiet, cancel, progress, {1, factor, 0.0, 0}).trial;
}

int expected_trials(const StrengthReduction& s) {
  const double range = s.highest_factor - s.lowest_factor;
  const int halvings = range > s.factor_tolerance
                           ? static_cast<int>(std::ceil(std::log2(range / s.factor_tolerance)))
                           : 0;
  return 2 + halvings;
}

StrengthReductionResult run_strength_reduction(const Scenario& scenario, const RunOptions& options,
                                               Observer& observer, const CancelToken& cancel) {
  const StrengthReduction& settings = scenario.strength_reduction;
  StrengthReductionResult result;
  result.answer.present = true;
  result.trial_duration = scenario.gravity_loading.duration + settings.hold;
  observer.on_start(particle_table(SimulationImpl(scenario, options).particles(), scenario));
  Progress progress;
  progress.stage = Stage::gravity;
  progress.stage_duration = result.trial_duration;
  progress.total_time = expected_trials(settings) * result.trial_duration;
  TrialClock clock;
  auto next = [&](double factor) {
    clock.factor = factor;
    TrialRun run = run_trial(scenario, options, observer, cancel, progress, clock);
    const bool failed = run.trial.failed();
    record(result, std::move(run));
    clock.before += result.trial_duration;
    clock.steps_before += result.answer.trials.back().steps;
    ++clock.number;
    return failed;
  };
  StrengthReductionAnswer& answer = result.answer;
  // The range must bracket the factor: the lowest stands and the highest fails.
  if (!next(settings.lowest_factor) && next(settings.highest_factor)) {
    answer.bracketed = true;
    // The midpoint test ends the search should the bracket ever stop narrowing in doubles.
    for (double middle = 0.5 * (answer.stable_factor + answer.failed_factor);
         answer.failed_factor - answer.stable_factor > settings.factor_tolerance &&
         middle > answer.stable_factor && middle < answer.failed_factor;
         middle = 0.5 * (answer.stable_factor + answer.failed_factor))
      next(middle);
    answer.factor_of_safety = 0.5 * (answer.stable_factor + answer.failed_factor);
  }
  finish(result, settings);
  for (Warning& warning : model_warnings(scenario))
    result.mechanism.warnings.push_back(std::move(warning));
  return result;
}

}  // namespace slopesph
