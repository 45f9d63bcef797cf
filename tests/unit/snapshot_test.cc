// A run continued from a snapshot (solver/snapshot.h) is the uninterrupted run, bit for bit: its
// particles, frames, samples and summary. The snapshot goes through visit_snapshot's field list
// into an empty one before it is restored, so a field the list misses shows as a difference.
#include <cstring>
#include <map>
#include <string>
#include <type_traits>
#include <vector>

#include <gtest/gtest.h>

#include "solver/simulation_impl.h"
#include "solver/snapshot.h"
#include "tests/results/tiny_scenario.h"

namespace slopesph {
namespace {

template <typename T>
struct is_vector : std::false_type {};
template <typename T>
struct is_vector<std::vector<T>> : std::true_type {};

// Every field of a snapshot as its bytes, by name.
using FieldBytes = std::map<std::string, std::string>;

FieldBytes field_bytes(const RunSnapshot& snapshot) {
  FieldBytes bytes;
  visit_snapshot(snapshot, [&](const char* name, const auto& field) {
    using T = std::decay_t<decltype(field)>;
    if constexpr (is_vector<T>::value) {
      bytes[name].assign(reinterpret_cast<const char*>(field.data()),
                         field.size() * sizeof(typename T::value_type));
    } else {
      bytes[name].assign(reinterpret_cast<const char*>(&field), sizeof field);
    }
  });
  return bytes;
}

// A snapshot made from nothing but visit_snapshot's fields.
RunSnapshot from_field_bytes(const FieldBytes& bytes) {
  RunSnapshot snapshot;
  visit_snapshot(snapshot, [&](const char* name, auto& field) {
    using T = std::decay_t<decltype(field)>;
    const std::string& b = bytes.at(name);
    if constexpr (is_vector<T>::value) {
      field.resize(b.size() / sizeof(typename T::value_type));
      std::memcpy(static_cast<void*>(field.data()), b.data(), b.size());
    } else {
      ASSERT_EQ(b.size(), sizeof field) << name;
      std::memcpy(static_cast<void*>(&field), b.data(), sizeof field);
    }
  });
  return snapshot;
}

// Everything a run reports, and a snapshot at every `every`-th pause point.
struct Recording final : Observer {
  explicit Recording(long snapshot_every) : every(snapshot_every) {}
  long every;
  long pause_points = 0;
  std::vector<RunSnapshot> snapshots;
  std::vector<std::size_t> frames_before, samples_before;  // of each snapshot
  std::vector<FieldBytes> frames;                          // time, position, stress
  std::vector<std::string> samples;                        // time, energies, monitors

  bool snapshot_due(bool /*stopping*/) override { return every > 0 && ++pause_points % every == 0; }
  void on_snapshot(const RunSnapshot& snapshot) override {
    snapshots.push_back(snapshot);
    frames_before.push_back(frames.size());
    samples_before.push_back(samples.size());
  }
  void on_frame(const FrameView& f) override {
    frames.push_back({{"time", bytes_of(&f.time, 1)},
                      {"position", bytes_of(f.position->data(), f.position->size())},
                      {"velocity", bytes_of(f.velocity->data(), f.velocity->size())},
                      {"stress", bytes_of(f.stress->data(), f.stress->size())},
                      {"plastic_strain",
                       bytes_of(f.plastic_strain->data(), f.plastic_strain->size())}});
  }
  void on_sample(const Sample& s) override {
    std::string bytes = bytes_of(&s.time, 1) + bytes_of(&s.input_acceleration, 1) +
                        bytes_of(&s.energies, 1);
    samples.push_back(bytes + bytes_of(s.monitors.data(), s.monitors.size()));
  }

  template <typename T>
  static std::string bytes_of(const T* values, std::size_t count) {
    return {reinterpret_cast<const char*>(values), count * sizeof(T)};
  }
};

struct Finished {
  FieldBytes state;  // the final snapshot's fields
  Summary summary;
};

Finished finish(SimulationImpl& simulation, Recording& recording) {
  CancelToken never;
  Summary summary = simulation.run(recording, never);
  return {field_bytes(simulation.snapshot()), std::move(summary)};
}

void expect_same_summary(const Summary& a, const Summary& b) {
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.csph_fallbacks, b.csph_fallbacks);
  EXPECT_EQ(a.simulated_time, b.simulated_time);
  EXPECT_EQ(a.highest_frequency, b.highest_frequency);
  EXPECT_EQ(a.energy.balance_error, b.energy.balance_error);
  EXPECT_EQ(a.gravity.kinetic_energy, b.gravity.kinetic_energy);
  EXPECT_EQ(a.gravity.steps, b.gravity.steps);
  EXPECT_EQ(a.warnings.size(), b.warnings.size());
}

void expect_resumed_run_equals_the_uninterrupted_one(const Scenario& scenario) {
  const RunOptions options{2};
  SimulationImpl whole(scenario, options);
  Recording uninterrupted(700);
  const Finished expected = finish(whole, uninterrupted);
  ASSERT_GE(uninterrupted.snapshots.size(), 3u);
  // At least one snapshot in each stage.
  EXPECT_EQ(uninterrupted.snapshots.front().run.stage, Stage::gravity);
  EXPECT_EQ(uninterrupted.snapshots.back().run.stage, Stage::shaking);

  for (std::size_t k : {std::size_t{0}, uninterrupted.snapshots.size() - 1}) {
    SCOPED_TRACE("snapshot " + std::to_string(k));
    const RunSnapshot& taken = uninterrupted.snapshots[k];
    SimulationImpl resumed(scenario, options);
    resumed.restore(from_field_bytes(field_bytes(taken)));
    Recording continued(0);
    const Finished got = finish(resumed, continued);
    ASSERT_EQ(expected.state.size(), got.state.size());
    for (const auto& [name, bytes] : expected.state)
      EXPECT_TRUE(bytes == got.state.at(name)) << name << " differs";
    const std::vector<FieldBytes> later_frames(
        uninterrupted.frames.begin() + static_cast<long>(uninterrupted.frames_before[k]),
        uninterrupted.frames.end());
    EXPECT_EQ(continued.frames.size(), later_frames.size());
    EXPECT_TRUE(continued.frames == later_frames);
    const std::vector<std::string> later_samples(
        uninterrupted.samples.begin() + static_cast<long>(uninterrupted.samples_before[k]),
        uninterrupted.samples.end());
    EXPECT_EQ(continued.samples.size(), later_samples.size());
    EXPECT_TRUE(continued.samples == later_samples);
    expect_same_summary(expected.summary, got.summary);
  }
}

TEST(Snapshot, ResumedRunEqualsTheUninterruptedOneBitwise) {
  expect_resumed_run_equals_the_uninterrupted_one(testing::tiny_slope_scenario());
}

// A compliant base's columns carry their forces and static reactions from step to step.
TEST(Snapshot, ResumedRunOnACompliantBaseEqualsTheUninterruptedOneBitwise) {
  Scenario scenario = testing::tiny_slope_scenario();
  scenario.base.type = BaseBoundary::Type::compliant;
  expect_resumed_run_equals_the_uninterrupted_one(scenario);
}

TEST(Snapshot, TakingOneChangesNothing) {
  const Scenario scenario = testing::tiny_slope_scenario();
  SimulationImpl plain(scenario, RunOptions{1}), observed(scenario, RunOptions{1});
  Recording none(0), often(97);
  const Finished a = finish(plain, none);
  const Finished b = finish(observed, often);
  EXPECT_GT(often.snapshots.size(), 10u);
  EXPECT_TRUE(a.state == b.state);
  EXPECT_TRUE(none.frames == often.frames);
  EXPECT_TRUE(none.samples == often.samples);
}

TEST(Snapshot, AnotherScenariosSnapshotIsRefused) {
  Scenario finer = testing::tiny_slope_scenario();
  finer.discretization.particle_spacing = 1.0;
  SimulationImpl coarse(testing::tiny_slope_scenario(), RunOptions{});
  SimulationImpl fine(finer, RunOptions{});
  EXPECT_THROW(fine.restore(coarse.snapshot()), std::invalid_argument);
}

// A cancelled run asks for its last snapshot before it stops.
TEST(Snapshot, CancelledRunOffersALastSnapshot) {
  struct StopAt final : Observer {
    CancelToken& cancel;
    long pauses = 0;
    bool asked_stopping = false;
    explicit StopAt(CancelToken& token) : cancel(token) {}
    bool snapshot_due(bool stopping) override {
      if (++pauses == 50) cancel.cancel();
      asked_stopping = asked_stopping || stopping;
      return stopping;
    }
    std::vector<long> steps;
    void on_snapshot(const RunSnapshot& s) override { steps.push_back(s.solver.steps); }
  };
  CancelToken cancel;
  StopAt observer(cancel);
  SimulationImpl simulation(testing::tiny_slope_scenario(), RunOptions{});
  EXPECT_THROW(simulation.run(observer, cancel), Cancelled);
  EXPECT_TRUE(observer.asked_stopping);
  ASSERT_EQ(observer.steps.size(), 1u);
  // Cancelled during pause point 50, seen at the next one, which follows step 50.
  EXPECT_EQ(observer.steps[0], 50);
}

}  // namespace
}  // namespace slopesph
