// What the Slurm executor hands to sbatch: the options every job gets, the batch script of one
// job (`slopesph run` on its scenario, then its exit code into a file), and the script of a job
// array whose task N runs the Nth job's script (a service sweep's members in one sbatch --array).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "server/service/job.h"

namespace slopesph::service {

struct SlurmOptions {
  std::string partition, account;  // "" : the cluster's default
  std::string time_limit;          // sbatch --time; "" : the partition's default
  std::vector<std::string> extra;  // further sbatch options, as given
  double poll_s = 2.0;             // between squeue calls
  // `slopesph` as the compute nodes find it; "" : this executable's own path.
  std::filesystem::path slopesph;
  int threads_per_job = 1;  // --cpus-per-task, and the run's --threads
  // The most jobs in Slurm at once (pending or running there), the rest held queued in the store;
  // 0: no limit.
  int max_in_slurm = 0;
  double checkpoint_interval_s = 300.0;
};

namespace slurm {

// The files of one job's folder (DATA/slurm/JOBID/).
inline constexpr const char* kScenarioName = "scenario.json";
inline constexpr const char* kScriptName = "job.sh";
inline constexpr const char* kProgressName = "progress.json";
inline constexpr const char* kExitCodeName = "exit_code";
inline constexpr const char* kOutputName = "slurm.out";

struct BatchJob {
  std::string id;
  std::filesystem::path dir;  // its folder, absolute
  std::filesystem::path out;  // where its result files go, absolute
  std::optional<SweepMembership> sweep;
};

// Resources, placement, limits and the operator's extras: what every job and array gets.
std::vector<std::string> common_options(const SlurmOptions& options);
// The script of one job, run with the job's folder as its working directory.
std::string job_script(const SlurmOptions& options, const BatchJob& job);
// An array's script: task N runs the script in dirs[N], its output into that folder.
std::string array_script(const std::vector<std::filesystem::path>& dirs);

}  // namespace slurm
}  // namespace slopesph::service
