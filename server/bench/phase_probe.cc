#include "server/bench/phase_probe.h"

#include <algorithm>
#include <ctime>

#include "solver/csph.h"
#include "solver/forces.h"

namespace slopesph::bench {

namespace {

CubicSplineKernel kernel_of(const Scenario& s) {
  return CubicSplineKernel(s.discretization.particle_spacing *
                           s.discretization.smoothing_length_ratio);
}

// Process CPU time, ms (all threads): the shared machine stretches wall time unpredictably.
double cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

template <typename Work>
double median_ms(int repeat, Work&& work) {
  std::vector<double> ms;
  for (int r = 0; r < repeat; ++r) {
    const double start = cpu_ms();
    work();
    ms.push_back(cpu_ms() - start);
  }
  std::sort(ms.begin(), ms.end());
  return ms[ms.size() / 2];
}

}  // namespace

PhaseTimes probe_phases(const SimulationImpl& sim, int threads, int repeat) {
  Particles p = sim.particles();  // the gradient pass writes the corrections
  const NeighbourList& list = sim.neighbours();
  const CubicSplineKernel kernel = kernel_of(sim.scenario());
  const MomentumParameters m = momentum_parameters(sim.scenario());
  const double radius = kernel.support_radius() + 0.2 * kernel.h();  // support + Verlet skin
  PairCache cache;
  const PairScratchPtr scratch = make_pair_scratch();  // reused, as the solver's step does
  MomentumColumns columns;
  std::vector<Eigen::Matrix2d> gradients;
  std::vector<Vec2> internal, viscous;
  compute_pair_cache(p, list, kernel, cache, threads);
  PhaseTimes t;
  t.neighbour_rebuild = median_ms(repeat, [&] {
    const NeighbourList rebuilt = find_neighbours(p.position, p.real, radius, threads);
  });
  t.pair_kernel = median_ms(repeat, [&] { compute_pair_cache(p, list, kernel, cache, threads); });
  t.velocity_gradient =
      median_ms(repeat, [&] { compute_velocity_gradients(p, list, cache, *scratch, gradients, threads); });
  t.momentum = median_ms(repeat, [&] {
    compute_stress_accelerations(p, list, cache, m, *scratch, columns, internal, viscous, threads);
  });
  return t;
}

FastForces fast_forces(const SimulationImpl& sim, int threads) {
  Particles p = sim.particles();  // the gradient pass writes the corrections the momentum reads
  const NeighbourList& list = sim.neighbours();
  PairCache cache;
  FastForces f;
  compute_pair_cache(p, list, kernel_of(sim.scenario()), cache, threads);
  compute_velocity_gradients(p, list, cache, f.velocity_gradient, threads);
  compute_stress_accelerations(p, list, cache, momentum_parameters(sim.scenario()), f.internal,
                               f.viscous, threads);
  f.total.resize(f.internal.size());
  for (std::size_t i = 0; i < f.total.size(); ++i) f.total[i] = f.internal[i] + f.viscous[i];
  return f;
}

}  // namespace slopesph::bench
