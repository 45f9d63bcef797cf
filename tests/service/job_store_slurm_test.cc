// The job store's side of the Slurm executor (job_store_slurm.cc, schema 7): a running job's
// Slurm job is kept across a restart, recovery keeps such jobs running for the executor to follow
// again, and a job queued again forgets its Slurm job.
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

TEST_F(JobStoreSlurmTest, ARunningJobsSlurmJobOutlivesARestart) {
  {
    JobStore store(database());
    store.insert_accepted(job("a"), 10);
    store.insert_accepted(job("b"), 10);
    store.claim_next();
    EXPECT_TRUE(store.attach_slurm_job("a", "4711"));
    EXPECT_FALSE(store.attach_slurm_job("b", "4712"));  // still queued: nothing to attach
    EXPECT_EQ(store.find("a", std::nullopt)->message, "submitted to Slurm as job 4711");
  }
  JobStore store(database());
  EXPECT_EQ(store.slurm_jobs(), (std::vector<std::pair<std::string, std::string>>{{"a", "4711"}}));
  EXPECT_EQ(store.slurm_job_of("a"), "4711");
  EXPECT_EQ(store.slurm_job_of("b"), std::nullopt);
  ASSERT_TRUE(store.mark_successful("a", "finished"));
  EXPECT_TRUE(store.slurm_jobs().empty());  // followed only while running
}

TEST_F(JobStoreSlurmTest, RecoveryKeepsJobsInSlurmRunningAndQueuesTheUnsubmittedAgain) {
  JobStore store(database());
  for (const char* id : {"in-slurm", "claimed-only"}) store.insert_accepted(job(id), 10);
  store.claim_next();
  store.claim_next();
  ASSERT_TRUE(store.attach_slurm_job("in-slurm", "12_3"));
  const RecoveryReport report = store.recover_interrupted(3, /*keep_slurm_jobs=*/true);
  EXPECT_EQ(report.requeued, 1);
  EXPECT_EQ(store.find("in-slurm", std::nullopt)->status, JobStatus::running);
  EXPECT_EQ(store.find("in-slurm", std::nullopt)->attempt, 1);
  EXPECT_EQ(store.find("claimed-only", std::nullopt)->status, JobStatus::accepted);
}

TEST_F(JobStoreSlurmTest, TheLocalExecutorsRecoveryQueuesThemAllAndForgetsTheirSlurmJobs) {
  JobStore store(database());
  store.insert_accepted(job("a"), 10);
  store.claim_next();
  ASSERT_TRUE(store.attach_slurm_job("a", "4711"));
  EXPECT_EQ(store.recover_interrupted(3).requeued, 1);
  EXPECT_EQ(store.find("a", std::nullopt)->status, JobStatus::accepted);
  EXPECT_EQ(store.slurm_job_of("a"), std::nullopt);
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
