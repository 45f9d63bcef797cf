// Same input, same output: a full run (gravity loading, shaking with Rayleigh damping, viscosity,
// artificial stress, plasticity) must give bitwise the same particle state with 1 and 2 threads.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>

#include "solver/damping.h"
#include "solver/simulation_impl.h"

namespace slopesph::testing {
namespace {

Particles run_small_slope(int threads, bool water_table = false) {
  Scenario s;
  if (water_table) {  // pore pressures and a density contrast (solver/pore_pressure.h)
    s.water_table.vertices = {{0.0, 8.0}, {30.0, 8.0}, {70.0, 40.0}, {100.0, 40.0}};
    s.materials[0].saturated_density = 2000.0;
  }
  s.discretization.particle_spacing = 4.0;
  s.gravity_loading.duration = 1.0;
  s.ground_motion.type = GroundMotion::Type::sine;
  s.ground_motion.amplitude = 6.0;  // m/s^2: strong enough that the toe yields
  s.ground_motion.duration = 1.5;
  s.ground_motion.ramp = 0.2;
  s.damping = rayleigh_from_ratio(0.05, 1.0, 10.0);
  SimulationImpl sim(s, {threads});
  Observer quiet;
  sim.run(quiet, CancelToken{});
  return sim.particles();
}

template <class T>
bool same_bytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

TEST(ThreadDeterminism, OneAndTwoThreadsGiveBitwiseIdenticalState) {
  const Particles one = run_small_slope(1), two = run_small_slope(2);
  long failed = 0;
  for (std::size_t i = 0; i < one.soil; ++i) failed += one.failed[i];
  ASSERT_GT(failed, 0) << "the case must exercise the plastic return";
  EXPECT_TRUE(same_bytes(one.position, two.position));
  EXPECT_TRUE(same_bytes(one.velocity, two.velocity));
  EXPECT_TRUE(same_bytes(one.stress, two.stress));
  EXPECT_TRUE(same_bytes(one.plastic_strain, two.plastic_strain));
  EXPECT_TRUE(same_bytes(one.density, two.density));
}

TEST(ThreadDeterminism, AWaterTableKeepsOneAndTwoThreadsBitwiseIdentical) {
  const Particles one = run_small_slope(1, true), two = run_small_slope(2, true);
  EXPECT_TRUE(same_bytes(one.position, two.position));
  EXPECT_TRUE(same_bytes(one.stress, two.stress));
  EXPECT_TRUE(same_bytes(one.pore_pressure, two.pore_pressure));
  EXPECT_TRUE(same_bytes(one.density, two.density));
  double largest = 0.0;
  for (double u : one.pore_pressure) largest = std::max(largest, u);
  EXPECT_GT(largest, 1e5) << "Pa: the case must carry pore pressures";
}

}  // namespace
}  // namespace slopesph::testing
