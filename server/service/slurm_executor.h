// The Slurm executor (`slopesph serve --executor slurm`): each queued job becomes one sbatch of a
// small batch script that calls `slopesph run` with the job's scenario and result folder under
// DATA (a filesystem the compute nodes share). One thread claims queued jobs, submits them, and
// every poll interval asks squeue once about all of them; a running job's progress comes from the
// progress file its run replaces (`slopesph run --progress-file`), its end from the exit code
// its script writes and Slurm's state (slurm_outcome.h). The Slurm job id is kept in the store,
// so a restarted service follows the jobs Slurm still has instead of submitting them again.
// Names in squeue are `slopesph-JOBID`; a service sweep's members go as job arrays named
// `slopesph-sweep-SWEEPID` (each member's Slurm id, ARRAY_TASK, in its log and status message).
#pragma once

#include <condition_variable>
#include <filesystem>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "server/service/event_log.h"
#include "server/service/executor.h"
#include "server/service/job_store.h"
#include "server/service/result_store.h"
#include "server/service/slurm_batch.h"

namespace slopesph::service {

class SlurmExecutor : public Executor {
 public:
  // Job folders (script, scenario, progress, Slurm's output) go under DATA/slurm/.
  SlurmExecutor(JobStore& store, ResultStore& results, EventLog& log,
                std::filesystem::path data_dir, SlurmOptions options);
  ~SlurmExecutor() override;
  SlurmExecutor(const SlurmExecutor&) = delete;
  SlurmExecutor& operator=(const SlurmExecutor&) = delete;

  RecoveryReport recover(JobStore& store, int max_attempts) override;
  void start() override;
  void stop() override;  // the Slurm jobs go on; the next start follows them again
  void notify_submitted() override;
  std::optional<JobStatus> dismiss(const std::string& id) override;
  PoolStatistics statistics() const override;

 private:
  // Stores the Slurm job of a running job that has one under its name but none in the store.
  void adopt_unrecorded(JobStore& store);
  void loop();
  void submit_queued();
  // Writes the job's folder (scenario and script); false, the job failed, when it cannot.
  bool prepare(const JobRecord& job);
  void submit(const JobRecord& job);
  // A sweep's members as one job array (at most MaxArraySize of them).
  void submit_array(const std::string& sweep_id, const std::vector<JobRecord>& members);
  // After sbatch: the job's Slurm id stored, or (dismissed meanwhile) its Slurm job cancelled.
  void attach(const JobRecord& job, const std::string& slurm_id);
  void fail_submission(const JobRecord& job, const std::string& why);
  void follow();
  // Slurm has started a pending job: it is running from now.
  void note_started(const SlurmJob& job);
  // Stores what the run's progress file says, when it is new; returns its steps per second.
  double record_progress(const std::string& id);
  void settle(const std::string& id, const std::string& slurm_id, const std::string& state,
              const std::string& reason);
  void publish(const std::string& id);
  void forget_cancelled(const std::map<std::string, std::string>& ended);
  std::filesystem::path job_dir(const std::string& id) const;

  JobStore& store_;
  ResultStore& results_;
  EventLog& log_;
  std::filesystem::path slurm_dir_;
  SlurmOptions options_;
  int max_array_size_ = 1001;  // the cluster's, read at start()

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  bool submitted_ = false;
  // Dismissed while in Slurm: job id -> Slurm job id, until Slurm says it ended (then its files
  // go).
  std::map<std::string, std::string> cancelling_;
  std::map<std::string, std::int64_t> last_step_;  // what was last recorded, per job
  std::map<std::string, int> awaiting_exit_code_;  // ended without one: polls since (loop only)
  PoolStatistics statistics_;
  std::thread thread_;
};

}  // namespace slopesph::service
