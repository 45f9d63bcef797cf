#include "server/results/run_job.h"

#include <chrono>
#include <stdexcept>

#include "server/results/atomic_file.h"
#include "server/results/hdf5_writer.h"
#include "server/results/xdmf_writer.h"
#include "solver/simulation.h"

namespace slopesph::results {
namespace {

using Clock = std::chrono::steady_clock;

// Sends every frame and sample to the HDF5 writer and passes progress on, at most every
// `progress_interval_s` of wall time and at every stage change.
class JobObserver final : public Observer {
 public:
  JobObserver(Hdf5ResultWriter& writer, const JobOptions& options)
      : writer_(writer), options_(options) {}

  void on_start(const ParticleTable& particles) override { writer_.on_start(particles); }
  void on_frame(const FrameView& frame) override { writer_.on_frame(frame); }
  void on_sample(const Sample& sample) override { writer_.on_sample(sample); }

  void on_progress(const Progress& progress) override {
    last_ = progress;
    const Clock::time_point now = Clock::now();
    const bool stage_changed = !reported_ || progress.stage != reported_stage_;
    const double since_report = std::chrono::duration<double>(now - reported_at_).count();
    if (stage_changed || since_report >= options_.progress_interval_s) report(progress, now);
  }

  // The solver is done; the files are being finished (or are finished: Stage::done).
  void enter_stage(Stage stage) {
    Progress progress = last_;
    progress.stage = stage;
    progress.time = progress.total_time;
    progress.stage_time = 0.0;
    progress.stage_duration = 0.0;
    report(progress, Clock::now());
  }

 private:
  void report(const Progress& progress, Clock::time_point now) {
    reported_ = true;
    reported_stage_ = progress.stage;
    reported_at_ = now;
    if (options_.on_progress) options_.on_progress(progress);
  }

  Hdf5ResultWriter& writer_;
  const JobOptions& options_;
  Progress last_;
  bool reported_ = false;
  Stage reported_stage_ = Stage::gravity;
  Clock::time_point reported_at_{};
};

JobFiles files_in(const std::filesystem::path& out_dir) {
  return {out_dir / "result.h5", out_dir / "result.xdmf", out_dir / "summary.json"};
}

// summary.json first: it is the last file written, its presence marks a complete result. The
// temporaries too: a killed process (no destructor ran) leaves them behind.
void remove_result_files(const JobFiles& files) noexcept {
  for (const std::filesystem::path& path : {files.summary, files.xdmf, files.hdf5}) {
    remove_quietly(path);
    remove_quietly(temporary_path(path));
  }
}

}  // namespace

JobResult run_job(const Scenario& scenario, const std::string& scenario_json,
                  const std::filesystem::path& out_dir, const JobOptions& options,
                  const CancelToken& cancel) {
  std::filesystem::create_directories(out_dir);
  const JobFiles files = files_in(out_dir);
  // A failed run must not leave a previous run's files looking like its own.
  remove_result_files(files);

  Simulation simulation(scenario, RunOptions{options.threads});
  Hdf5ResultWriter writer(files.hdf5, scenario, scenario_json);
  JobObserver observer(writer, options);
  const Summary summary = simulation.run(observer, cancel);

  observer.enter_stage(Stage::writing);
  try {
    writer.finish(summary);
    write_xdmf(files.xdmf, files.hdf5.filename().string(), writer.particle_count(),
               writer.frames());
    write_text_file_atomically(
        files.summary, summary_to_json(summary, summary_identity(options.job_id, scenario_json)));
  } catch (...) {
    remove_result_files(files);
    throw;
  }
  observer.enter_stage(Stage::done);
  return {files, summary};
}

}  // namespace slopesph::results
