// `slopesph bench`: times the full shaking-stage step (neighbour update, CSPH, strain rate,
// Mohr-Coulomb return, Rayleigh damping, artificial viscosity, boundaries, integration) and
// prints one JSON line. A figure counts only when its validation passes (docs/performance.md).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "server/bench/bench_case.h"
#include "server/bench/bench_options.h"
#include "server/bench/machine_info.h"
#include "server/bench/phase_probe.h"
#include "server/command_line.h"
#include "server/commands.h"
#include "solver/reference_forces.h"
#include "solver/forces.h"

namespace slopesph::cli {

namespace {

using nlohmann::json;

constexpr double kSeedCoefficient = 1.525e-5;  // s per step per N log10 N (seed paper)
constexpr double kValidationTolerance = 1e-9;  // double: only summation order may differ

struct Timing {
  std::vector<double> ms_per_step;      // wall clock, one per repetition, sorted
  std::vector<double> cpu_ms_per_step;  // process CPU time (all threads), sorted
  long rebuilds = 0;
};

// Process CPU time, ms: on a shared machine it tells the work done from the time spent waiting
// for a core (a loaded machine stretches wall time, mostly at the threads' barriers).
double cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

Timing time_repetitions(SimulationImpl& sim, bench::ShakingDriver& driver,
                        const bench::BenchOptions& o) {
  Timing t;
  const long rebuilds_before = sim.neighbour_rebuilds();
  for (int r = 0; r < o.repeat; ++r) {
    const double cpu_start = cpu_ms();
    const auto start = std::chrono::steady_clock::now();
    driver.steps(o.steps);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    t.ms_per_step.push_back(ms / static_cast<double>(o.steps));
    t.cpu_ms_per_step.push_back((cpu_ms() - cpu_start) / static_cast<double>(o.steps));
  }
  std::sort(t.ms_per_step.begin(), t.ms_per_step.end());
  std::sort(t.cpu_ms_per_step.begin(), t.cpu_ms_per_step.end());
  t.rebuilds = sim.neighbour_rebuilds() - rebuilds_before;
  return t;
}

// Listed neighbours per soil particle, and those inside the kernel support 2h. The step's list is
// a half list for soil (each soil pair once, from its lower index): a pair counts for both ends.
std::pair<double, double> mean_neighbours(const SimulationImpl& sim) {
  const Particles& p = sim.particles();
  const NeighbourList& list = sim.neighbours();
  const double h = sim.scenario().discretization.particle_spacing *
                   sim.scenario().discretization.smoothing_length_ratio;
  double listed = 0.0, inside = 0.0;
  for (std::size_t i = 0; i < p.soil; ++i) {
    for (std::uint32_t k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
      const std::uint32_t j = list.indices[k];
      const double ends = j > i && j < p.soil && i < list.lower_from ? 2.0 : 1.0;
      listed += ends;
      if ((p.position[i] - p.position[j]).norm() < 2.0 * h) inside += ends;
    }
  }
  const double soil = static_cast<double>(p.soil);
  return {listed / soil, inside / soil};
}

json validate(const SimulationImpl& sim, int threads) {
  const Particles& p = sim.particles();
  const Scenario& s = sim.scenario();
  const CubicSplineKernel kernel(s.discretization.particle_spacing *
                                 s.discretization.smoothing_length_ratio);
  const ReferenceForces ref = reference_forces(p, kernel, momentum_parameters(s));
  const ReferenceForces stepped_ref =
      reference_forces(p, kernel, momentum_parameters(s), ReferenceCorrections::carried);
  const bench::FastForces fast = bench::fast_forces(sim, threads);
  std::vector<Vec2> reference_total(ref.internal.size());
  for (std::size_t i = 0; i < reference_total.size(); ++i)
    reference_total[i] = ref.internal[i] + ref.viscous[i];
  const std::vector<Vec2> stepped(p.internal_acceleration.begin(),
                                  p.internal_acceleration.begin() + static_cast<long>(p.soil));
  const double total = max_relative_difference(fast.total, reference_total);
  const double step_internal = max_relative_difference(stepped, stepped_ref.internal);
  const double gradient =
      max_relative_difference(fast.velocity_gradient, ref.velocity_gradient);
  const double worst = std::max({total, step_internal, gradient});
  return {{"max_relative_difference", std::max(total, step_internal)},
          {"acceleration", total},
          {"step_internal_acceleration", step_internal},
          {"velocity_gradient", gradient},
          {"tolerance", kValidationTolerance},
          {"pass", worst <= kValidationTolerance}};  // NaN fails
}

// Shares of the CPU time of a step (the probe times CPU, not wall, see phase_probe.h).
json phase_split(const bench::PhaseTimes& t, double step_ms, double rebuilds_per_step) {
  const double rebuild = t.neighbour_rebuild * rebuilds_per_step;
  const double other = step_ms - rebuild - t.pair_kernel - t.velocity_gradient - t.momentum;
  auto share = [&](double ms) { return std::round(1000.0 * ms / step_ms) / 10.0; };
  return {{"clock", "process CPU time"},
          {"neighbour_rebuild_ms_per_call", t.neighbour_rebuild},
          {"pair_kernel_ms", t.pair_kernel},
          {"velocity_gradient_ms", t.velocity_gradient},
          {"momentum_ms", t.momentum},
          {"other_ms", other},
          {"percent",
           {{"neighbour_rebuild_amortised", share(rebuild)},
            {"pair_kernel", share(t.pair_kernel)},
            {"velocity_gradient", share(t.velocity_gradient)},
            {"momentum", share(t.momentum)},
            {"other", share(other)}}}};
}

int bench_parsed(const bench::BenchOptions& o) {
  const double dp = bench::spacing_for(o.particles, Scenario{});
  SimulationImpl sim(bench::bench_scenario(dp), {o.threads});
  bench::prepare_shaking_state(sim);
  bench::ShakingDriver driver(sim);
  driver.first_evaluation();
  driver.steps(o.steps);  // warm-up: caches, page faults, first plastic returns
  const Timing timing = time_repetitions(sim, driver, o);
  const double memory = bench::peak_memory_bytes();

  const double n = static_cast<double>(sim.particles().real);
  const double best = timing.ms_per_step.front();
  const double median = timing.ms_per_step[timing.ms_per_step.size() / 2];
  const double median_s = median / 1000.0;
  const auto [listed, inside] = mean_neighbours(sim);
  const double total_steps = static_cast<double>(o.steps) * o.repeat;
  const bench::PhaseTimes phases = bench::probe_phases(sim, o.threads, o.repeat);
  driver.undamped_step();  // after the timing and the probe: the reference has no damping stress
  const json validation = validate(sim, o.threads);

  const json report = {
      {"case", "default-slope shaking step"},
      {"N", sim.particles().real},
      {"soil_particles", sim.particles().soil},
      {"spacing_m", dp},
      {"h_over_dp", sim.scenario().discretization.smoothing_length_ratio},
      {"mean_neighbours", inside},
      {"mean_listed_neighbours", listed},
      {"precision", o.precision},
      {"threads", o.threads},
      {"cpu", bench::cpu_model()},
      {"compiler", bench::compiler()},
      {"git_commit", bench::git_commit()},
      {"steps_per_repetition", o.steps},
      {"repetitions", o.repeat},
      {"ms_per_step_best", best},
      {"ms_per_step_median", median},
      {"ms_per_step_all", timing.ms_per_step},
      {"cpu_ms_per_step_best", timing.cpu_ms_per_step.front()},
      {"cpu_ms_per_step_median", timing.cpu_ms_per_step[timing.cpu_ms_per_step.size() / 2]},
      {"phases", phase_split(phases, timing.cpu_ms_per_step[timing.cpu_ms_per_step.size() / 2],
                             static_cast<double>(timing.rebuilds) / total_steps)},
      {"particle_steps_per_s", n / median_s},
      {"particle_steps_per_s_per_core", n / median_s / o.threads},
      {"us_per_particle_step", 1e3 * median / n},
      {"seed_ratio", kSeedCoefficient * n * std::log10(n) / median_s},
      {"neighbour_rebuilds", timing.rebuilds},
      {"peak_memory_bytes_per_particle", memory / n},
      {"load_average_1min", bench::load_average()},
      {"state_checksum", bench::state_checksum(sim.particles())},
      {"validation", validation}};
  std::cout << report.dump() << std::endl;
  return validation.at("pass").get<bool>() ? 0 : 1;
}

}  // namespace

Command add_bench_command(CLI::App& slopesph) {
  auto options = std::make_shared<bench::BenchOptions>();
  CLI::App* bench =
      slopesph.add_subcommand("bench", "benchmark the solver step, one JSON line per run");
  bench::add_bench_options(*bench, *options);
  return {bench, [options] { return bench_parsed(*options); }};
}

}  // namespace slopesph::cli
