// A made-up run for testing the result writer without the solver: a few particles whose every
// field value encodes (frame, particle, component), so a reader can check what it finds.
#pragma once

#include <cstddef>

#include "solver/observer.h"
#include "solver/scenario.h"
#include "solver/summary.h"

namespace slopesph::testing {

struct SyntheticSize {
  std::size_t particles = 7;
  std::size_t frames = 3;
  std::size_t samples = 11;
};

Scenario synthetic_scenario();  // two monitors: "crest", "toe"
// Every field nonzero and distinct, a consistent energy budget, and two warnings (one message
// with a non-ASCII character).
Summary synthetic_summary();

// The value every field holds: distinct per frame, particle and component.
double synthetic_value(std::size_t frame, std::size_t particle, int component);
double synthetic_frame_time(std::size_t frame);    // s
double synthetic_sample_time(std::size_t sample);  // s
// The energies of a sample: every member distinct (k + t for the k-th member of Energies), so a
// series written under the wrong name shows.
Energies synthetic_energies(std::size_t sample);

// Calls on_start, then interleaves samples and frames as a solver would.
void feed_synthetic_run(Observer& observer, const Scenario& scenario, SyntheticSize size);

}  // namespace slopesph::testing
