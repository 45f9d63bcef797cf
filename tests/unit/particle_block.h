// Test beds: a block of soil particles (no base, no ghosts) on a square lattice, optionally
// disordered, with its neighbour list and pair cache, for the pair-loop tests; and a small square
// elastic model on the rigid base, for the step tests.
#pragma once

#include <random>

#include "solver/forces.h"
#include "solver/kernel.h"
#include "solver/neighbour_search.h"
#include "solver/particles.h"
#include "solver/scenario.h"

namespace slopesph::testing {

constexpr double kBlockSpacing = 0.5;            // m
constexpr double kBlockH = 1.2 * kBlockSpacing;  // m, the default smoothing length
constexpr double kBlockDensity = 1610.0;         // kg/m^3

// `jitter` displaces each particle by up to that fraction of a spacing in x and y.
inline Particles particle_block(int columns, int rows, double jitter, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> shift(-jitter * kBlockSpacing, jitter * kBlockSpacing);
  Particles p;
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < columns; ++i)
      p.position.emplace_back((i + 0.5) * kBlockSpacing + shift(random),
                              (j + 0.5) * kBlockSpacing + shift(random));
  p.soil = p.real = p.position.size();
  p.velocity.assign(p.real, Vec2::Zero());
  p.density.assign(p.real, kBlockDensity);
  p.mass.assign(p.real, kBlockDensity * kBlockSpacing * kBlockSpacing);
  p.stress.assign(p.real, Stress{});
  p.pore_pressure.assign(p.real, 0.0);  // dry
  p.artificial_stress.assign(p.real, Stress{});
  p.correction.assign(p.real, uncorrected());  // the plain gradient until a CSPH pass
  return p;
}

// Appends particles (soil, same lattice mass) after the block.
inline void add_particles(Particles& p, std::initializer_list<Vec2> positions) {
  for (const Vec2& x : positions) p.position.push_back(x);
  p.soil = p.real = p.position.size();
  p.velocity.resize(p.real, Vec2::Zero());
  p.density.resize(p.real, kBlockDensity);
  p.mass.resize(p.real, kBlockDensity * kBlockSpacing * kBlockSpacing);
  p.stress.resize(p.real, Stress{});
  p.pore_pressure.resize(p.real, 0.0);
  p.artificial_stress.resize(p.real, Stress{});
  p.correction.resize(p.real, uncorrected());
}

struct Pairs {
  NeighbourList list;
  PairCache cache;
};

// Neighbours within the kernel support of every real particle, among all particles.
inline Pairs pairs_of(const Particles& p) {
  Pairs pairs;
  pairs.list = find_neighbours(p.position, p.real, 2.0 * kBlockH, 1);
  compute_pair_cache(p, pairs.list, CubicSplineKernel(kBlockH), pairs.cache, 1);
  return pairs;
}

// A `side` x `side` m elastic square at 1 m spacing on the rigid base, nothing shaking.
inline Scenario elastic_square(double side) {
  Scenario s;
  s.geometry.type = Geometry::Type::polygon;
  s.geometry.vertices = {{0, 0}, {side, 0}, {side, side}, {0, side}};
  s.discretization.particle_spacing = 1.0;
  s.ground_motion.type = GroundMotion::Type::none;
  s.materials[0].cohesion_peak = s.materials[0].cohesion_residual = 1e12;  // stays elastic
  return s;
}

}  // namespace slopesph::testing
