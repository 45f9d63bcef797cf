// An Observer that writes result.h5 (layout: docs/results-format.md). Frames go to disk as they
// arrive; monitor, input-motion and energy samples are small and are written by finish().
// The file is built under `result.h5.tmp` and only renamed to its final name by finish(), so a
// reader never sees half a file. Every HDF5 call holds hdf5_mutex().
// A checkpoint (checkpoint.h) closes the file so far as a segment, `result.h5.part<k>`, and the
// frames that follow go to the next; a run resumed from the checkpoint starts a segment after its
// last one, and finish() copies the segments' frames into result.h5 (an HDF5 file written into
// when the process is killed may be unreadable: a committed segment is never written again).
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "solver/observer.h"
#include "solver/scenario.h"
#include "solver/summary.h"

namespace slopesph::results {

struct FrameRecord {
  std::string group;  // "/frames/000000"
  double time = 0.0;  // s since the start of shaking
};

// The samples so far, kept in memory until finish().
struct RecordedSeries {
  std::vector<double> time;                // s
  std::vector<double> input_acceleration;  // m/s^2
  std::vector<Energies> energies;          // J/m
  struct MonitorSeries {
    std::vector<double> displacement, velocity, acceleration;  // T x 2, row-major
  };
  std::vector<MonitorSeries> monitors;
};

// What the writer has recorded, for a checkpoint: with the committed segments it is all a
// resumed writer needs.
struct WriterState {
  std::size_t particle_count = 0;
  std::vector<FrameRecord> frames;
  RecordedSeries series;
  // Frames written by the end of each committed segment (segment k: result.h5.part<k>).
  std::vector<std::size_t> segment_frames;
};

class Hdf5ResultWriter final : public Observer {
 public:
  // Creates the temporary file and writes /metadata. Throws std::runtime_error when it cannot.
  Hdf5ResultWriter(std::filesystem::path final_path, const Scenario& scenario,
                   const std::string& scenario_json);
  // Goes on from `state` (a checkpoint's): removes the segments after its own, which a killed run
  // left, and starts the next. Throws std::runtime_error when one of its segments is missing.
  Hdf5ResultWriter(std::filesystem::path final_path, const Scenario& scenario,
                   const WriterState& state);
  // Without finish(): closes and deletes the temporary file (cancelled or failed run).
  ~Hdf5ResultWriter() override;
  Hdf5ResultWriter(const Hdf5ResultWriter&) = delete;
  Hdf5ResultWriter& operator=(const Hdf5ResultWriter&) = delete;

  void on_start(const ParticleTable& particles) override;
  void on_frame(const FrameView& frame) override;
  void on_sample(const Sample& sample) override;

  // Writes the buffered series and /summary, closes, fsyncs and renames to the final path.
  void finish(const Summary& summary);

  // Closes the file so far as the next committed segment (fsynced, renamed) and opens the one
  // after; returns the state that a checkpoint stores with the solver's snapshot.
  WriterState commit_segment();
  // Removes segment files k >= `first` of `final_path` (all of them with 0).
  static void remove_segments(const std::filesystem::path& final_path, std::size_t first = 0);

  const std::filesystem::path& final_path() const { return final_path_; }
  const std::filesystem::path& temporary_path() const { return temporary_path_; }
  const std::vector<FrameRecord>& frames() const { return frames_; }
  std::size_t particle_count() const { return particle_count_; }
  // The samples recorded (also after finish()) and each monitor's group name under /monitors.
  const RecordedSeries& series() const { return series_; }
  const std::vector<std::string>& monitor_groups() const { return monitor_groups_; }

 private:
  struct OpenFile;  // the HDF5 file and its top-level groups
  void name_monitor_groups();
  void open_segment();               // the next segment, frames only; caller holds hdf5_mutex()
  std::filesystem::path current_path() const;  // the file being written
  void assemble_segments();          // into file_; caller holds hdf5_mutex()
  void write_series();
  void write_summary(const Summary& summary);

  std::filesystem::path final_path_;
  std::filesystem::path temporary_path_;
  std::vector<Monitor> monitors_;
  std::vector<std::string> monitor_groups_;
  std::unique_ptr<OpenFile> file_;
  RecordedSeries series_;
  std::vector<FrameRecord> frames_;
  std::vector<std::size_t> segment_frames_;
  std::size_t particle_count_ = 0;
  bool started_ = false;
  bool finished_ = false;
};

// HDF5 group name for a monitor: its name, or "monitor_<i>" when the name is unusable in a path.
std::string monitor_group_name(const std::string& name, std::size_t index);

// result.h5.part<k> beside `final_path`.
std::filesystem::path segment_path(const std::filesystem::path& final_path, std::size_t k);

}  // namespace slopesph::results
