#include "server/service/slurm_outcome.h"

namespace slopesph::service::slurm {
namespace {

// `slopesph run`'s exit codes (run_command.cc).
constexpr int kExitIo = 1, kExitUsage = 2, kExitUnstable = 3;
constexpr int kExitResumable = 75, kExitInterrupted = 130;

std::string with_error(std::string text, const FinishedRun& run) {
  return run.last_error.empty() ? text : text + ": " + run.last_error;
}

Failure memory_limit(const std::string& job) {
  return Failure{FailureReason::out_of_memory,
                 job +
                     " exceeded its memory limit; a larger particle_spacing_m needs less, "
                     "or the service's --slurm-extra can ask for more (--mem)"};
}

// What slurmstepd writes into the job's output when Slurm's accounting poll
// (JobAcctGatherParams=OverMemoryKill, a cluster without memory cgroups) kills a step past its
// --mem: "error: StepId=N.batch exceeded memory limit (X > Y), being killed", then "error:
// Exceeded job memory limit". The job then ends FAILED, with no exit code from the script.
bool killed_for_memory(const std::string& last_line) {
  return last_line.find("exceeded memory limit") != std::string::npos ||
         last_line.find("Exceeded job memory limit") != std::string::npos;
}

// The failures Slurm itself caused, whatever the script managed to write before it was killed.
std::optional<Failure> slurm_ended(const FinishedRun& run) {
  const std::string job = "Slurm job " + run.slurm_job_id;
  if (run.state == "TIMEOUT" || run.state == "DEADLINE")
    return Failure{FailureReason::timeout, job + " reached its time limit (" + run.state + ")"};
  if (run.state == "OUT_OF_MEMORY") return memory_limit(job);
  if (run.state == "CANCELLED")
    return Failure{FailureReason::cancelled, job + " was cancelled in Slurm, not by the service"};
  if (run.state == "NODE_FAIL" || run.state == "BOOT_FAIL" || run.state == "PREEMPTED" ||
      run.state == "REVOKED")
    return Failure{FailureReason::interrupted,
                   job + " ended with " + run.state + " (its node, not the run)"};
  return std::nullopt;
}

}  // namespace

bool ended_by_slurm(const std::string& state) {
  return slurm_ended({"", std::nullopt, state, "", ""}).has_value();
}

std::optional<Failure> failure_of(const FinishedRun& run) {
  if (run.exit_code == 0) return std::nullopt;
  if (auto ended = slurm_ended(run)) return ended;
  const std::string job = "Slurm job " + run.slurm_job_id;
  if (!run.exit_code) {
    if (run.state.empty())
      return Failure{FailureReason::interrupted,
                     job + " ended while nobody watched and Slurm no longer knows it"};
    if (killed_for_memory(run.last_error)) return memory_limit(job);
    return Failure{FailureReason::internal,
                   with_error(job + " ended " + run.state + " before the run finished", run)};
  }
  switch (*run.exit_code) {
    case kExitUsage:
      return Failure{FailureReason::validation, with_error("the scenario was refused", run)};
    case kExitUnstable:
      return Failure{FailureReason::numerical_instability, with_error("the run failed", run)};
    case kExitIo:
      if (run.last_error.find("out of memory") != std::string::npos)
        return Failure{FailureReason::out_of_memory, run.last_error};
      return Failure{FailureReason::internal, with_error("the run failed", run)};
    case kExitResumable:
    case kExitInterrupted:
      return Failure{FailureReason::interrupted,
                     with_error(job + " stopped the run with a signal", run)};
    default:
      return Failure{
          FailureReason::internal,
          with_error(job + "'s batch script exited with " + std::to_string(*run.exit_code), run)};
  }
}

}  // namespace slopesph::service::slurm
