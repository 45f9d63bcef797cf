// Soil that crosses a periodic seam re-enters at the other (domain.h: wrap_into_period). Check: a
// periodic elastic layer (tests/verification/layer.h, 4 m wide, 20 m high, 1 m spacing) set
// sliding at 20 m/s over the rigid base. The base shears the lowest rows and a shear wave rises
// (Vs ~ 290 m/s), while the rows above it slide on: by 0.05 s the upper part of the column at
// x = 3.5 m has passed the seam at 4 m. The model is the same in every column, so each row must
// stay the same in every column after the crossings: a particle wrapped to the wrong place, or a
// neighbour list not rebuilt after the wrap, would change its neighbourhood by a spacing and its
// velocity by O(1) m/s. Before the wrap the guard stopped such a run ("beyond the right wall").
#include <algorithm>
#include <cmath>
#include <map>

#include <gtest/gtest.h>

#include "solver/boundaries.h"
#include "solver/domain.h"
#include "tests/verification/layer.h"

namespace slopesph::testing {
namespace {

constexpr double kSlideSpeed = 20.0;  // m/s, below a tenth of the P-wave speed
constexpr double kRunTime = 0.05;     // s

TEST(PeriodicSides, SoilCrossingASeamReentersAtTheOther) {
  const Scenario s = elastic_layer(RayleighDamping{0.0, 0.0});
  SimulationImpl sim(s, {2});
  Particles& p = sim.particles();
  std::vector<double> start_x(p.soil);
  for (std::size_t i = 0; i < p.soil; ++i) {
    p.velocity[i] = {kSlideSpeed, 0.0};
    start_x[i] = p.position[i].x();
  }
  update_ghosts(p);  // the images slide too (boundaries.h)
  const Forcing still{Vec2::Zero(), 0.0, true, true};
  const double dt = sim.stable_step(false);
  sim.evaluate(dt, still);
  for (double t = 0.0; t < kRunTime; t += dt) ASSERT_NO_THROW(sim.step(dt, still)) << "t = " << t;

  const ModelDomain domain = model_domain(s);
  const double width = domain.walls.right - domain.walls.left;
  std::map<long, std::vector<std::size_t>> rows;  // by lattice row
  long crossed = 0;
  for (std::size_t i = 0; i < p.soil; ++i) {
    const double x = p.position[i].x();
    EXPECT_GE(x, domain.walls.left) << "particle " << i;
    EXPECT_LT(x, domain.walls.right) << "particle " << i;
    // The position is the start plus the displacement, less whole periods: 1e-9 m covers the
    // round-off of ~300 additions of v dt.
    const double periods = (start_x[i] + p.displacement[i].x() - x) / width;
    EXPECT_NEAR(periods, std::round(periods), 1e-9) << "particle " << i;
    crossed += std::lround(periods) != 0;
    rows[std::lround(std::floor(p.position[i].y() / s.discretization.particle_spacing))].push_back(i);
  }
  EXPECT_GE(crossed, 10);  // measured 14: the x = 3.5 m column above y ~ 6 m
  for (const auto& [row, members] : rows) {
    const Vec2& v0 = p.velocity[members.front()];
    const double d0 = p.displacement[members.front()].x();
    for (std::size_t i : members) {
      // The rows differ by round-off of the summation order (the lists' orders differ), grown
      // in the sheared layer: 3e-5 m/s measured at 0.05 s, and already 2.6e-5 at 0.02 s, before
      // any crossing. A wrong wrap gives O(1) m/s: 1e-3 of the sliding speed tells them apart.
      EXPECT_NEAR(p.velocity[i].x(), v0.x(), 1e-3 * kSlideSpeed) << "row " << row;
      EXPECT_NEAR(p.velocity[i].y(), v0.y(), 1e-3 * kSlideSpeed) << "row " << row;
      EXPECT_NEAR(p.displacement[i].x(), d0, 1e-3 * kSlideSpeed * kRunTime) << "row " << row;
    }
  }
}

}  // namespace
}  // namespace slopesph::testing
