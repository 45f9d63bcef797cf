// How a Slurm job's end becomes the service job's outcome (slurm_outcome.h), and the word
// splitting of --slurm-extra: every case without a cluster (slurm_executor_test.py has one).
#include "server/service/slurm_batch.h"
#include "server/service/slurm_commands.h"
#include "server/service/slurm_outcome.h"

#include <gtest/gtest.h>

namespace slopesph::service::slurm {
namespace {

Failure failed(const FinishedRun& run) {
  const auto failure = failure_of(run);
  EXPECT_TRUE(failure.has_value());
  return failure.value_or(Failure{});
}

TEST(SlurmOutcome, ExitZeroSucceedsWhateverTheStateSays) {
  EXPECT_FALSE(failure_of({"7", 0, "COMPLETED", "None", ""}));
  EXPECT_FALSE(failure_of({"7", 0, "", "", ""}));  // forgotten by Slurm after it ended well
}

TEST(SlurmOutcome, TheRunsExitCodesKeepTheirReasons) {
  EXPECT_EQ(failed({"7", 2, "FAILED", "NonZeroExitCode", "x"}).reason, FailureReason::validation);
  EXPECT_EQ(failed({"7", 3, "FAILED", "", ""}).reason, FailureReason::numerical_instability);
  EXPECT_EQ(failed({"7", 1, "FAILED", "", "slopesph run: cannot write"}).reason,
            FailureReason::internal);
  EXPECT_EQ(failed({"7", 1, "FAILED", "", "slopesph run: out of memory; no result"}).reason,
            FailureReason::out_of_memory);
  const Failure missing = failed({"7", 127, "FAILED", "", "sh: 1: slopesph: not found"});
  EXPECT_EQ(missing.reason, FailureReason::internal);
  EXPECT_NE(missing.detail.find("exited with 127: sh: 1: slopesph: not found"), std::string::npos);
}

TEST(SlurmOutcome, SlurmsOwnEndsWinOverTheSignalledRunsCode) {
  // The time limit's SIGTERM makes `slopesph run` write a checkpoint and exit 75.
  EXPECT_EQ(failed({"7", 75, "TIMEOUT", "TimeLimit", ""}).reason, FailureReason::timeout);
  EXPECT_EQ(failed({"7", std::nullopt, "TIMEOUT", "", ""}).reason, FailureReason::timeout);
  EXPECT_EQ(failed({"7", std::nullopt, "OUT_OF_MEMORY", "", ""}).reason,
            FailureReason::out_of_memory);
  EXPECT_EQ(failed({"7", 130, "CANCELLED", "", ""}).reason, FailureReason::cancelled);
  EXPECT_EQ(failed({"7", std::nullopt, "NODE_FAIL", "", ""}).reason, FailureReason::interrupted);
  EXPECT_EQ(failed({"7", std::nullopt, "PREEMPTED", "", ""}).reason, FailureReason::interrupted);
}

TEST(SlurmOutcome, AStepKilledByTheAccountingPollForItsMemoryIsOutOfMemory) {
  // As Slurm 22.05 ended it with JobAcctGatherParams=OverMemoryKill and no cgroups: FAILED,
  // ExitCode 0:9, no exit code from the script, slurmstepd's lines last in the output.
  EXPECT_EQ(failed({"7", std::nullopt, "FAILED", "JobLaunchFailure",
                    "slurmstepd-node1: error: Exceeded job memory limit"})
                .reason,
            FailureReason::out_of_memory);
  EXPECT_EQ(failed({"7", std::nullopt, "FAILED", "",
                    "slurmstepd-node1: error: StepId=7.batch exceeded memory limit (56025088 > "
                    "52428800), being killed"})
                .reason,
            FailureReason::out_of_memory);
  EXPECT_EQ(failed({"7", std::nullopt, "FAILED", "", "Segmentation fault"}).reason,
            FailureReason::internal);
}

TEST(SlurmOutcome, RetryableOnlyWhereTheScenarioIsNotAtFault) {
  EXPECT_TRUE(is_retryable(failed({"7", std::nullopt, "NODE_FAIL", "", ""}).reason));
  EXPECT_TRUE(is_retryable(failed({"7", std::nullopt, "", "", ""}).reason));  // lost
  EXPECT_FALSE(is_retryable(failed({"7", 75, "TIMEOUT", "", ""}).reason));
  EXPECT_FALSE(is_retryable(failed({"7", std::nullopt, "OUT_OF_MEMORY", "", ""}).reason));
  EXPECT_FALSE(is_retryable(failed({"7", std::nullopt, "CANCELLED", "", ""}).reason));
}

TEST(SlurmOutcome, OnlySlurmsOwnEndsNeedNoExitCode) {
  for (const char* state : {"TIMEOUT", "OUT_OF_MEMORY", "CANCELLED", "NODE_FAIL", "PREEMPTED"})
    EXPECT_TRUE(ended_by_slurm(state)) << state;
  for (const char* state : {"COMPLETED", "FAILED", ""})
    EXPECT_FALSE(ended_by_slurm(state)) << state;
}

TEST(SlurmOutcome, AJobSlurmForgotWithoutAnExitCodeWasInterrupted) {
  const Failure lost = failed({"42", std::nullopt, "", "", ""});
  EXPECT_EQ(lost.reason, FailureReason::interrupted);
  EXPECT_NE(lost.detail.find("42"), std::string::npos);
}

TEST(SlurmWords, QuotesKeepAWordWhole) {
  EXPECT_EQ(split_words(""), std::vector<std::string>{});
  EXPECT_EQ(split_words(" --mem=8G  --qos=long "),
            (std::vector<std::string>{"--mem=8G", "--qos=long"}));
  EXPECT_EQ(split_words("--comment='two words' -C \"a b\" ''"),
            (std::vector<std::string>{"--comment=two words", "-C", "a b", ""}));
}

TEST(SlurmWords, ShellQuoteSurvivesQuotes) {
  EXPECT_EQ(shell_quote("/data/it's"), "'/data/it'\\''s'");
}

TEST(SlurmCommands, AMissingProgramIsExit127NotACrash) {
  const CommandResult result = run_command({"/nonexistent/squeue"});
  EXPECT_EQ(result.exit_code, 127);
}

TEST(SlurmBatch, ArrayTaskNRunsTheNthJobsScriptIntoItsFolder) {
  const std::string script = array_script({"/d/slurm/a", "/d/slurm/it's"});
  EXPECT_NE(script.find("0) dir='/d/slurm/a' ;;"), std::string::npos) << script;
  EXPECT_NE(script.find("1) dir='/d/slurm/it'\\''s' ;;"), std::string::npos) << script;
  EXPECT_NE(script.find("exec /bin/sh \"$dir/job.sh\" > \"$dir/slurm.out\" 2>&1"),
            std::string::npos)
      << script;
}

TEST(SlurmBatch, EveryJobGetsItsResourcesAndTheOperatorsExtras) {
  SlurmOptions options;
  options.threads_per_job = 4;
  options.partition = "batch";
  options.time_limit = "1:00:00";
  options.extra = {"--mem=2G"};
  EXPECT_EQ(common_options(options),
            (std::vector<std::string>{"--cpus-per-task=4", "--ntasks=1", "--no-requeue",
                                      "--partition=batch", "--time=1:00:00", "--mem=2G"}));
}

}  // namespace
}  // namespace slopesph::service::slurm
