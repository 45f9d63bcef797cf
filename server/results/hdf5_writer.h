// An Observer that writes result.h5 (layout: docs/results-format.md). Frames go to disk as they
// arrive; monitor, input-motion and energy samples are small and are written by finish().
// The file is built under `result.h5.tmp` and only renamed to its final name by finish(), so a
// reader never sees half a file. Every HDF5 call holds hdf5_mutex().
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

class Hdf5ResultWriter final : public Observer {
 public:
  // Creates the temporary file and writes /metadata. Throws std::runtime_error when it cannot.
  Hdf5ResultWriter(std::filesystem::path final_path, const Scenario& scenario,
                   const std::string& scenario_json);
  // Without finish(): closes and deletes the temporary file (cancelled or failed run).
  ~Hdf5ResultWriter() override;
  Hdf5ResultWriter(const Hdf5ResultWriter&) = delete;
  Hdf5ResultWriter& operator=(const Hdf5ResultWriter&) = delete;

  void on_start(const ParticleTable& particles) override;
  void on_frame(const FrameView& frame) override;
  void on_sample(const Sample& sample) override;

  // Writes the buffered series and /summary, closes, fsyncs and renames to the final path.
  void finish(const Summary& summary);

  const std::filesystem::path& final_path() const { return final_path_; }
  const std::filesystem::path& temporary_path() const { return temporary_path_; }
  const std::vector<FrameRecord>& frames() const { return frames_; }
  std::size_t particle_count() const { return particle_count_; }

 private:
  struct OpenFile;  // the HDF5 file and its top-level groups
  struct Series;    // buffered samples
  void write_series();
  void write_summary(const Summary& summary);

  std::filesystem::path final_path_;
  std::filesystem::path temporary_path_;
  std::vector<Monitor> monitors_;
  std::vector<std::string> monitor_groups_;
  std::unique_ptr<OpenFile> file_;
  std::unique_ptr<Series> series_;
  std::vector<FrameRecord> frames_;
  std::size_t particle_count_ = 0;
  bool started_ = false;
  bool finished_ = false;
};

// HDF5 group name for a monitor: its name, or "monitor_<i>" when the name is unusable in a path.
std::string monitor_group_name(const std::string& name, std::size_t index);

}  // namespace slopesph::results
