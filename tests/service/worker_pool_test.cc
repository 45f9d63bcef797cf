// The workers: runs to published files, real progress, cancellation, wall-time limit, shutdown.
#include "server/service/result_files.h"
#include "server/service/worker_pool.h"

#include <gtest/gtest.h>

#include <chrono>

#include "tests/service/fake_contract.h"
#include "tests/service/service_test_support.h"

namespace slopesph::service {
namespace {

using testing::eventually;

class WorkerPoolTest : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = testing::scratch_directory("pool");
    store_ = std::make_unique<JobStore>(directory_ / "jobs.sqlite3");
    results_ = std::make_unique<ResultStore>(directory_ / "jobs");
    events_ = std::make_unique<EventLog>(directory_ / "logs");
  }
  void TearDown() override {
    pool_.reset();
    store_.reset();
    std::filesystem::remove_all(directory_);
  }
  void start_pool(double timeout_s = 0.0, int workers = 1) {
    pool_ = std::make_unique<WorkerPool>(*store_, *results_, *events_, testing::fake_runner(log_),
                                         PoolOptions{.workers = workers,
                                                     .threads_per_job = 1,
                                                     .job_timeout_s = timeout_s,
                                                     .progress_write_interval_s = 0.0});
    pool_->start();
  }
  void submit(const std::string& id, const std::string& scenario) {
    ASSERT_TRUE(store_->insert_accepted({id, "", scenario, {}, 25.0, "", std::nullopt}, 100));
    if (pool_) pool_->notify_submitted();
  }
  JobStatus status(const std::string& id) const { return store_->find(id, std::nullopt)->status; }
  bool has_files(const std::string& id) const {
    return std::filesystem::exists(results_->file(id, "summary.json")) ||
           std::filesystem::exists(directory_ / "jobs" / (id + ".partial"));
  }
  bool solver_stopped() const { return pool_->statistics().running == 0; }

  std::filesystem::path directory_;
  testing::FakeRunLog log_;
  std::unique_ptr<JobStore> store_;
  std::unique_ptr<ResultStore> results_;
  std::unique_ptr<EventLog> events_;
  std::unique_ptr<WorkerPool> pool_;
};

TEST_F(WorkerPoolTest, RunPublishesFilesThenMarksSuccessful) {
  start_pool();
  submit("a", R"({"steps": 5, "step_ms": 1})");
  ASSERT_TRUE(eventually([&] { return status("a") == JobStatus::successful; }));
  for (const ResultFile& file : kResultFiles) {
    EXPECT_TRUE(std::filesystem::exists(results_->file("a", file.name))) << file.name;
  }
  EXPECT_FALSE(std::filesystem::exists(directory_ / "jobs" / "a.partial"));
  const auto job = store_->find("a", std::nullopt);
  EXPECT_EQ(job->progress.step, 5);
  EXPECT_EQ(job->progress.simulated_time_s, 25.0);
}

TEST_F(WorkerPoolTest, TheRunsWarningsReachTheStoreAndItsMessage) {
  start_pool();
  submit("two", R"({"steps": 2, "step_ms": 1, "warnings": [
      {"code": "energy_balance", "message": "closes to 2 %"},
      {"code": "csph_fallbacks", "message": "3 fallbacks"}]})");
  submit("one", R"({"steps": 2, "step_ms": 1,
      "warnings": [{"code": "near_instability", "message": "dt at 99 % of the limit"}]})");
  submit("none", R"({"steps": 2, "step_ms": 1})");
  for (const char* id : {"two", "one", "none"}) {
    ASSERT_TRUE(eventually([&] { return status(id) == JobStatus::successful; })) << id;
  }
  const auto two = store_->find("two", std::nullopt);
  EXPECT_EQ(two->message, "finished with 2 warnings");
  ASSERT_EQ(two->warnings.size(), 2u);
  EXPECT_EQ(two->warnings[0].code, "energy_balance");
  EXPECT_EQ(two->warnings[0].message, "closes to 2 %");
  EXPECT_EQ(two->warnings[1].code, "csph_fallbacks");
  EXPECT_EQ(two->warnings[1].message, "3 fallbacks");
  const auto one = store_->find("one", std::nullopt);
  EXPECT_EQ(one->message, "finished with 1 warning");
  ASSERT_EQ(one->warnings.size(), 1u);
  EXPECT_EQ(one->warnings[0].code, "near_instability");
  const auto none = store_->find("none", std::nullopt);
  EXPECT_EQ(none->message, "finished");
  EXPECT_TRUE(none->warnings.empty());
}

TEST_F(WorkerPoolTest, ProgressIsWhatTheRunReported) {
  start_pool();
  submit("a", R"({"steps": 100000, "step_ms": 1})");
  ASSERT_TRUE(eventually([&] { return store_->find("a", std::nullopt)->progress.step > 10; }));
  const auto job = store_->find("a", std::nullopt);
  EXPECT_EQ(job->status, JobStatus::running);
  EXPECT_EQ(job->progress.stage, "gravity");
  EXPECT_DOUBLE_EQ(job->progress.simulated_time_s,
                   25.0 * static_cast<double>(job->progress.step) / 100000.0);
  pool_->dismiss("a");
}

TEST_F(WorkerPoolTest, DismissStopsTheRunningSolver) {
  start_pool();
  submit("a", R"({"steps": 100000, "step_ms": 5})");
  ASSERT_TRUE(eventually([&] { return log_.steps > 3; }));
  EXPECT_EQ(pool_->dismiss("a"), JobStatus::running);
  EXPECT_EQ(status("a"), JobStatus::dismissed);  // at once; the solver stops after
  ASSERT_TRUE(eventually([&] { return solver_stopped(); }));
  const long steps_after = log_.steps;
  EXPECT_EQ(status("a"), JobStatus::dismissed);
  EXPECT_FALSE(has_files("a"));
  submit("b", R"({"steps": 2, "step_ms": 1})");  // the worker is free again
  ASSERT_TRUE(eventually([&] { return status("b") == JobStatus::successful; }));
  EXPECT_EQ(log_.steps, steps_after + 2);
}

TEST_F(WorkerPoolTest, DismissDequeuesAWaitingJob) {
  start_pool();
  submit("long", R"({"steps": 100000, "step_ms": 5})");
  submit("waiting", R"({"steps": 1, "step_ms": 1})");
  // Its solver, not only its claim: `running` in the store comes first, and a DELETE landing
  // between the two rightly keeps the solver from ever starting.
  ASSERT_TRUE(eventually([&] { return log_.runs_started == 1; }));
  EXPECT_EQ(pool_->dismiss("waiting"), JobStatus::accepted);
  pool_->dismiss("long");
  ASSERT_TRUE(eventually([&] { return solver_stopped(); }));
  submit("after", R"({"steps": 1, "step_ms": 1})");  // the worker skips "waiting" to reach it
  ASSERT_TRUE(eventually([&] { return status("after") == JobStatus::successful; }));
  EXPECT_EQ(status("waiting"), JobStatus::dismissed);
  EXPECT_EQ(log_.runs_started, 2);
}

// A solver slow to reach its next cancellation check (a 2 s step here) does not hold DELETE.
TEST_F(WorkerPoolTest, DismissDoesNotWaitForTheSolverToStop) {
  start_pool();
  submit("a", R"({"steps": 100, "step_ms": 2000})");
  // Inside its first step: a run only started may still see the dismissal before that step.
  ASSERT_TRUE(eventually([&] { return log_.steps_begun == 1; }));
  const auto before = std::chrono::steady_clock::now();
  EXPECT_EQ(pool_->dismiss("a"), JobStatus::running);
  EXPECT_LT(std::chrono::steady_clock::now() - before, std::chrono::milliseconds(500));
  EXPECT_EQ(status("a"), JobStatus::dismissed);
  ASSERT_TRUE(eventually([&] { return solver_stopped(); }));
  EXPECT_EQ(status("a"), JobStatus::dismissed);
  EXPECT_FALSE(has_files("a"));
  EXPECT_EQ(log_.steps, 1);  // the step under way when it was dismissed, no more
}

// Dismissed after the run's last look at its cancel token: the run publishes its files, but the
// job may not become successful, and the files go.
TEST_F(WorkerPoolTest, ARunFinishingAsItIsDismissedEndsDismissedWithoutFiles) {
  start_pool();
  submit("a", R"({"steps": 1, "step_ms": 1000})");
  ASSERT_TRUE(eventually([&] { return log_.steps_begun == 1; }));  // past its only check
  EXPECT_EQ(pool_->dismiss("a"), JobStatus::running);
  ASSERT_TRUE(eventually([&] { return solver_stopped(); }));
  EXPECT_EQ(log_.steps, 1);  // the run did finish
  EXPECT_EQ(status("a"), JobStatus::dismissed);
  EXPECT_FALSE(has_files("a"));
}

TEST_F(WorkerPoolTest, DismissOfAFinishedJobDeletesItsFiles) {
  start_pool();
  submit("a", R"({"steps": 1, "step_ms": 1})");
  ASSERT_TRUE(eventually([&] { return status("a") == JobStatus::successful; }));
  EXPECT_EQ(pool_->dismiss("a"), JobStatus::successful);
  EXPECT_FALSE(has_files("a"));
  EXPECT_EQ(pool_->dismiss("a"), JobStatus::dismissed);  // idempotent
}

TEST_F(WorkerPoolTest, WallTimeLimitFailsTheJobWithTimeout) {
  start_pool(0.2);
  submit("a", R"({"steps": 100000, "step_ms": 5})");
  ASSERT_TRUE(eventually([&] { return status("a") == JobStatus::failed; }));
  const auto job = store_->find("a", std::nullopt);
  EXPECT_EQ(job->failure->reason, FailureReason::timeout);
  EXPECT_FALSE(is_retryable(job->failure->reason));
}

TEST_F(WorkerPoolTest, ClassifiedFailureIsRecordedWithItsReason) {
  start_pool();
  submit("a", R"({"steps": 1, "step_ms": 1, "fail": "numerical_instability"})");
  ASSERT_TRUE(eventually([&] { return status("a") == JobStatus::failed; }));
  const auto job = store_->find("a", std::nullopt);
  EXPECT_EQ(job->failure->reason, FailureReason::numerical_instability);
  EXPECT_FALSE(has_files("a"));
}

TEST_F(WorkerPoolTest, ShutdownPutsTheRunningJobBackInTheQueue) {
  start_pool();
  submit("a", R"({"steps": 100000, "step_ms": 5})");
  // Its solver, not only its claim: a stop before the run begins takes the claimed-mid-stop path.
  ASSERT_TRUE(eventually([&] { return log_.runs_started == 1; }));
  pool_->stop();
  const auto job = store_->find("a", std::nullopt);
  EXPECT_EQ(job->status, JobStatus::accepted);
  EXPECT_EQ(job->attempt, 1);  // a deliberate stop is not a failed attempt
}

TEST_F(WorkerPoolTest, SeveralWorkersRunJobsAtOnce) {
  start_pool(0.0, 2);
  submit("a", R"({"steps": 100000, "step_ms": 5})");
  submit("b", R"({"steps": 100000, "step_ms": 5})");
  ASSERT_TRUE(eventually([&] { return pool_->statistics().running == 2; }));
  pool_->dismiss("a");
  pool_->dismiss("b");
}

}  // namespace
}  // namespace slopesph::service
