// The job store's side of the Slurm executor (job_store_slurm.cc, schema 7): a job in Slurm is
// accepted while Slurm keeps it pending and running once Slurm has started it, its Slurm job is
// kept across a restart, recovery keeps such jobs for the executor to follow again, a job queued
// again forgets its Slurm job, and with Slurm the running jobs count against the queue limit.
#include <unistd.h>

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "server/service/job_store.h"

namespace slopesph::service {
namespace {

class JobStoreSlurmTest : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = std::filesystem::temp_directory_path() /
                 ("slopesph-store-slurm-" + std::to_string(::getpid()) + "-" +
                  ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(directory_);
    std::filesystem::create_directories(directory_);
  }
  void TearDown() override { std::filesystem::remove_all(directory_); }
  std::filesystem::path database() const { return directory_ / "jobs.sqlite3"; }
  static NewJob job(const std::string& id) {
    return {id, "", R"({"steps": 1})", {}, 25.0, "job " + id, std::nullopt};
  }

  std::filesystem::path directory_;
};

TEST_F(JobStoreSlurmTest, AJobInSlurmIsAcceptedUntilSlurmStartsItAndOutlivesARestart) {
  {
    JobStore store(database());
    store.insert_accepted(job("a"), 10);
    store.insert_accepted(job("b"), 10);
    ASSERT_EQ(store.claim_next(Claim::to_submit)->id, "a");
    EXPECT_TRUE(store.attach_slurm_job("a", "4711"));
    EXPECT_FALSE(store.attach_slurm_job("b", "4712"));  // still queued: nothing to attach
    const JobRecord pending = *store.find("a", std::nullopt);
    EXPECT_EQ(pending.status, JobStatus::accepted);
    EXPECT_EQ(pending.started, "");
    EXPECT_EQ(pending.message, "pending in Slurm as job 4711");
    store.note_slurm_pending("a", "pending in Slurm as job 4711 (reason Resources)");
    EXPECT_EQ(store.find("a", std::nullopt)->message,
              "pending in Slurm as job 4711 (reason Resources)");
  }
  JobStore store(database());
  EXPECT_EQ(store.slurm_jobs(), (std::vector<SlurmJob>{{"a", "4711", false}}));
  EXPECT_EQ(store.claim_next()->id, "b");  // a is Slurm's, not the queue's
  EXPECT_FALSE(store.claim_next());
  EXPECT_EQ(store.slurm_job_of("a"), "4711");
  EXPECT_EQ(store.slurm_job_of("b"), std::nullopt);
  ASSERT_TRUE(store.mark_slurm_started("a", "running in Slurm as job 4711"));
  EXPECT_FALSE(store.mark_slurm_started("a", "again"));
  const JobRecord running = *store.find("a", std::nullopt);
  EXPECT_EQ(running.status, JobStatus::running);
  EXPECT_NE(running.started, "");
  store.note_slurm_pending("a", "pending again?");  // a started job is not pending any more
  EXPECT_EQ(store.find("a", std::nullopt)->message, "running in Slurm as job 4711");
  EXPECT_EQ(store.slurm_jobs(), (std::vector<SlurmJob>{{"a", "4711", true}}));
  ASSERT_TRUE(store.mark_successful("a", "finished"));
  EXPECT_TRUE(store.slurm_jobs().empty());  // followed only until it ends
}

TEST_F(JobStoreSlurmTest, RecoveryKeepsJobsInSlurmAndQueuesTheUnsubmittedAgain) {
  JobStore store(database());
  for (const char* id : {"running", "pending", "claimed-only"}) store.insert_accepted(job(id), 10);
  for (int i = 0; i < 3; ++i) store.claim_next(Claim::to_submit);
  ASSERT_TRUE(store.attach_slurm_job("running", "12_3"));
  ASSERT_TRUE(store.mark_slurm_started("running", "running in Slurm as job 12_3"));
  ASSERT_TRUE(store.attach_slurm_job("pending", "12_4"));
  const RecoveryReport report = store.recover_interrupted(3, /*keep_slurm_jobs=*/true);
  EXPECT_EQ(report.requeued, 1);
  EXPECT_EQ(store.find("running", std::nullopt)->status, JobStatus::running);
  EXPECT_EQ(store.find("running", std::nullopt)->attempt, 1);
  EXPECT_EQ(store.find("pending", std::nullopt)->status, JobStatus::accepted);
  EXPECT_EQ(store.slurm_job_of("pending"), "12_4");
  EXPECT_EQ(store.find("claimed-only", std::nullopt)->status, JobStatus::accepted);
  EXPECT_EQ(store.claim_next()->id, "claimed-only");
  EXPECT_FALSE(store.claim_next());
}

TEST_F(JobStoreSlurmTest, TheLocalExecutorsRecoveryQueuesThemAllAndForgetsTheirSlurmJobs) {
  JobStore store(database());
  store.insert_accepted(job("a"), 10);
  store.insert_accepted(job("b"), 10);
  store.claim_next(Claim::to_submit);
  store.claim_next(Claim::to_submit);
  ASSERT_TRUE(store.attach_slurm_job("a", "4711"));
  ASSERT_TRUE(store.mark_slurm_started("a", "running in Slurm as job 4711"));
  ASSERT_TRUE(store.attach_slurm_job("b", "4712"));
  EXPECT_EQ(store.recover_interrupted(3).requeued, 1);
  for (const char* id : {"a", "b"}) {
    EXPECT_EQ(store.find(id, std::nullopt)->status, JobStatus::accepted);
    EXPECT_EQ(store.slurm_job_of(id), std::nullopt);
  }
}

TEST_F(JobStoreSlurmTest, WithSlurmTheRunningJobsCountAgainstTheQueueLimit) {
  JobStore local(directory_ / "local.sqlite3");
  JobStore slurm(database());
  slurm.count_running_as_waiting(true);
  for (JobStore* store : {&local, &slurm}) {
    ASSERT_TRUE(store->insert_accepted(job("a"), 2));
    store->claim_next();
    ASSERT_TRUE(store->insert_accepted(job("b"), 2));
  }
  EXPECT_TRUE(local.insert_accepted(job("c"), 2));  // b waits, a has its worker
  EXPECT_FALSE(slurm.insert_accepted(job("c"), 2));  // a and b both wait in Slurm's queue
  EXPECT_EQ(slurm.insert_once(job("c"), "key", 2).outcome, Submission::Outcome::queue_full);
  ASSERT_TRUE(slurm.mark_successful("a", "finished"));
  EXPECT_TRUE(slurm.insert_accepted(job("c"), 2));
}

}  // namespace
}  // namespace slopesph::service
