// The SQLite job store: transitions, queue bound, pagination and filters, crash recovery, schema.
#include "server/service/job_store.h"
#include "server/service/sqlite_db.h"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <filesystem>

namespace slopesph::service {
namespace {

class JobStoreTest : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = std::filesystem::temp_directory_path() /
                 ("slopesph-store-" + std::to_string(::getpid()) + "-" +
                  ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(directory_);
    std::filesystem::create_directories(directory_);
  }
  void TearDown() override { std::filesystem::remove_all(directory_); }
  std::filesystem::path database() const { return directory_ / "jobs.sqlite3"; }

  static NewJob job(const std::string& id, const std::string& owner = "",
                    std::map<std::string, std::string> tags = {}) {
    return {id, owner, R"({"steps": 1})", std::move(tags), 25.0, "job " + id, std::nullopt};
  }

  std::filesystem::path directory_;
};

TEST_F(JobStoreTest, AcceptedJobIsFoundWithItsFields) {
  JobStore store(database());
  const auto inserted = store.insert_accepted(job("a", "alice", {{"site", "x"}}), 10);
  ASSERT_TRUE(inserted);
  EXPECT_EQ(inserted->status, JobStatus::accepted);
  const auto found = store.find("a", std::nullopt);
  ASSERT_TRUE(found);
  EXPECT_EQ(found->owner, "alice");
  EXPECT_EQ(found->tags.at("site"), "x");
  EXPECT_EQ(found->attempt, 1);
  EXPECT_EQ(found->progress.total_time_s, 25.0);
  EXPECT_FALSE(found->created.empty());
  EXPECT_TRUE(found->started.empty());
}

// find() reuses one compiled statement (Database::reuse); it must be reset after each use, or it
// would keep a read snapshot open: another connection's later commit would stay invisible and
// the WAL could not be checkpointed.
TEST_F(JobStoreTest, ReusedFindSeesEveryCommitAndHoldsNoSnapshot) {
  JobStore store(database());
  ASSERT_TRUE(store.insert_accepted(job("a"), 10));
  for (int round = 0; round < 3; ++round) {
    ASSERT_TRUE(store.find("a", std::nullopt));
    EXPECT_FALSE(store.find("missing", std::nullopt));
    Database other(database());
    other.execute("UPDATE jobs SET message = 'round " + std::to_string(round) + "' WHERE id = 'a'");
    EXPECT_EQ(store.find("a", std::nullopt)->message, "round " + std::to_string(round));
    // A full checkpoint needs every reader out of the WAL: it fails with SQLITE_BUSY otherwise.
    auto checkpoint = other.prepare("PRAGMA wal_checkpoint(TRUNCATE)");
    ASSERT_TRUE(checkpoint.step());
    EXPECT_EQ(checkpoint.integer(0), 0) << "busy: a statement still holds a read snapshot";
  }
}

TEST_F(JobStoreTest, AnIdempotencyKeyMakesOneJobPerScenarioAndOwner) {
  using Outcome = Submission::Outcome;
  {
    JobStore store(database());
    const Submission first = store.insert_once(job("a"), "key-1", 10);
    ASSERT_EQ(first.outcome, Outcome::created);
    const Submission again = store.insert_once(job("b"), "key-1", 10);  // same scenario
    EXPECT_EQ(again.outcome, Outcome::replayed);
    EXPECT_EQ(again.job->id, "a");
    NewJob other = job("c");
    other.scenario_json = R"({"steps": 2})";
    const Submission reused = store.insert_once(other, "key-1", 10);
    EXPECT_EQ(reused.outcome, Outcome::key_reused);
    EXPECT_EQ(reused.job->id, "a");
    EXPECT_EQ(store.insert_once(job("d", "bob"), "key-1", 10).outcome, Outcome::created);
    EXPECT_FALSE(store.find("b", std::nullopt));
    EXPECT_FALSE(store.find("c", std::nullopt));
  }
  JobStore reopened(database());  // the key is in the file: it survives a restart
  EXPECT_EQ(reopened.insert_once(job("e"), "key-1", 10).job->id, "a");
  // After 24 h the key is free again: a new job.
  Database(database())
      .execute(
          "UPDATE idempotency_keys SET created = strftime('%Y-%m-%dT%H:%M:%fZ', 'now', '-25 "
          "hours')");
  const Submission later = reopened.insert_once(job("f"), "key-1", 10);
  EXPECT_EQ(later.outcome, Outcome::created);
  EXPECT_EQ(later.job->id, "f");
  EXPECT_EQ(reopened.insert_once(job("g"), "key-2", 0).outcome, Outcome::queue_full);
}

TEST_F(JobStoreTest, FiltersByCreationAndDurationAndCountsEveryMatch) {
  JobStore store(database());
  for (const char* id : {"a", "b", "c"}) ASSERT_TRUE(store.insert_accepted(job(id), 10));
  Database direct(database());
  direct.execute(R"sql(
UPDATE jobs SET created = '2026-01-01T00:00:00.000Z', started = '2026-01-01T00:00:01.000Z',
  finished = '2026-01-01T00:00:11.000Z', status = 'successful' WHERE id = 'a';
UPDATE jobs SET created = '2026-06-01T00:00:00.000Z', started = '2026-06-01T00:00:00.000Z',
  finished = '2026-06-01T00:02:00.000Z', status = 'failed' WHERE id = 'b';
UPDATE jobs SET created = '2026-12-01T00:00:00.000Z' WHERE id = 'c';
)sql");
  const auto ids = [&](const JobQuery& query) {
    std::vector<std::string> found;
    for (const JobRecord& record : store.list(query).jobs) found.push_back(record.id);
    return found;
  };
  JobQuery query;
  query.created_from = "2026-03-01T00:00:00.000Z";
  EXPECT_EQ(ids(query), (std::vector<std::string>{"c", "b"}));
  query.created_to = "2026-07-01T00:00:00.000Z";
  EXPECT_EQ(ids(query), (std::vector<std::string>{"b"}));
  JobQuery durations;
  durations.min_duration_s = 60.0;  // b ran 120 s, a 10 s, c has not started
  EXPECT_EQ(ids(durations), (std::vector<std::string>{"b"}));
  durations.min_duration_s.reset();
  durations.max_duration_s = 60.0;
  EXPECT_EQ(ids(durations), (std::vector<std::string>{"a"}));
  JobQuery page;
  page.limit = 1;
  const JobPage first = store.list(page);
  EXPECT_EQ(first.jobs.size(), 1u);
  EXPECT_EQ(first.matched, 3);
  JobQuery none;
  none.no_process_matches = true;
  EXPECT_EQ(store.list(none).matched, 0);
  EXPECT_EQ(store.find("a", std::nullopt)->name, "job a");
}

TEST_F(JobStoreTest, ASweepIsInsertedWithAllItsMembersOrNotAtAll) {
  JobStore store(database());
  ASSERT_TRUE(store.insert_accepted(job("lone"), 10));
  NewSweep sweep{"s1", "alice", "screen", {{"campaign", "c"}}, "grid",
                 nlohmann::json::parse(R"([{"pointer": "/a", "values": [1, 2, 3]}])"),
                 R"({"vary": {"/a": [1, 2, 3]}})"};
  std::vector<NewJob> members;
  for (int i = 0; i < 3; ++i) {
    NewJob member = job("m" + std::to_string(i), "alice");
    member.sweep = SweepMembership{"s1", i, {{"/a", i + 1}}};
    members.push_back(member);
  }
  // 1 waiting + 3 members > 3: nothing is inserted, and the answer says how many wait.
  const SweepSubmission full = store.insert_sweep(sweep, members, std::nullopt, 3);
  EXPECT_EQ(full.outcome, Submission::Outcome::queue_full);
  EXPECT_EQ(full.queued, 1);
  EXPECT_FALSE(store.find_sweep("s1", std::nullopt));
  EXPECT_FALSE(store.find("m0", std::nullopt));

  const SweepSubmission made = store.insert_sweep(sweep, members, std::string("k"), 4);
  ASSERT_EQ(made.outcome, Submission::Outcome::created);
  EXPECT_EQ(made.sweep->member_count, 3);
  EXPECT_EQ(made.sweep->tags.at("campaign"), "c");
  const std::vector<JobRecord> listed = store.sweep_members("s1");
  ASSERT_EQ(listed.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(listed[i].id, "m" + std::to_string(i));
    ASSERT_TRUE(listed[i].sweep);
    EXPECT_EQ(listed[i].sweep->index, i);
    EXPECT_EQ(listed[i].sweep->varied["/a"], i + 1);
    EXPECT_TRUE(listed[i].scenario_json.empty());  // members are listed without their scenario
  }
  EXPECT_EQ(store.find("m2", std::nullopt)->sweep->varied["/a"], 3);
  EXPECT_FALSE(store.find("lone", std::nullopt)->sweep);

  JobQuery query;
  query.sweep_id = "s1";
  EXPECT_EQ(store.list(query).matched, 3);
  EXPECT_FALSE(store.find_sweep("s1", std::string("bob")));  // another owner's
  EXPECT_EQ(store.list_sweeps(std::string("alice"), 10).matched, 1);
  EXPECT_EQ(store.list_sweeps(std::string("bob"), 10).matched, 0);
}

TEST_F(JobStoreTest, ASweepsIdempotencyKeyReplaysTheSameRequestAndRefusesAnother) {
  JobStore store(database());
  NewSweep sweep{"s1", "", "", {}, "zip", nlohmann::json::array(), R"({"a": 1})"};
  NewJob member = job("m0");
  member.sweep = SweepMembership{"s1", 0, {}};
  ASSERT_EQ(store.insert_sweep(sweep, {member}, std::string("k"), 10).outcome,
            Submission::Outcome::created);
  NewSweep again = sweep;
  again.id = "s2";
  NewJob other = job("m1");
  other.sweep = SweepMembership{"s2", 0, {}};
  const SweepSubmission replay = store.insert_sweep(again, {other}, std::string("k"), 10);
  EXPECT_EQ(replay.outcome, Submission::Outcome::replayed);
  EXPECT_EQ(replay.sweep->id, "s1");
  again.request_json = R"({"a": 2})";
  EXPECT_EQ(store.insert_sweep(again, {other}, std::string("k"), 10).outcome,
            Submission::Outcome::key_reused);
  EXPECT_FALSE(store.find("m1", std::nullopt));  // neither made a job
}

TEST_F(JobStoreTest, AnIdempotencyKeyReplayMustMatchTheSubscriberToo) {
  JobStore store(database());
  NewJob with_callbacks = job("a");
  with_callbacks.subscriber = Subscriber{"http://h/ok", std::nullopt, std::nullopt,
                                         "0123456789abcdef", ""};
  ASSERT_EQ(store.insert_once(with_callbacks, "k", 10).outcome, Submission::Outcome::created);
  NewJob same = with_callbacks;
  same.id = "b";
  EXPECT_EQ(store.insert_once(same, "k", 10).outcome, Submission::Outcome::replayed);
  NewJob other_secret = same;
  other_secret.subscriber->secret = "fedcba9876543210";
  EXPECT_EQ(store.insert_once(other_secret, "k", 10).outcome, Submission::Outcome::key_reused);
  NewJob without = same;
  without.subscriber.reset();
  EXPECT_EQ(store.insert_once(without, "k", 10).outcome, Submission::Outcome::key_reused);
  EXPECT_FALSE(store.find("b", std::nullopt));
}

TEST_F(JobStoreTest, OwnerFilterHidesOtherOwnersJobs) {
  JobStore store(database());
  store.insert_accepted(job("a", "alice"), 10);
  EXPECT_TRUE(store.find("a", std::string("alice")));
  EXPECT_FALSE(store.find("a", std::string("bob")));
  JobQuery query;
  query.owner = "bob";
  EXPECT_TRUE(store.list(query).jobs.empty());
}

TEST_F(JobStoreTest, QueueBoundCountsOnlyWaitingJobs) {
  JobStore store(database());
  EXPECT_TRUE(store.insert_accepted(job("a"), 2));
  EXPECT_TRUE(store.insert_accepted(job("b"), 2));
  EXPECT_FALSE(store.insert_accepted(job("c"), 2));
  ASSERT_TRUE(store.claim_next());  // a runs: one place free again
  EXPECT_TRUE(store.insert_accepted(job("c"), 2));
}

TEST_F(JobStoreTest, ClaimTakesTheOldestAcceptedJobOnce) {
  JobStore store(database());
  store.insert_accepted(job("first"), 10);
  store.insert_accepted(job("second"), 10);
  const auto claimed = store.claim_next();
  ASSERT_TRUE(claimed);
  EXPECT_EQ(claimed->id, "first");
  EXPECT_EQ(claimed->status, JobStatus::running);
  EXPECT_FALSE(claimed->started.empty());
  EXPECT_EQ(store.claim_next()->id, "second");
  EXPECT_FALSE(store.claim_next());
}

TEST_F(JobStoreTest, TransitionsOnlyFromAllowedStatuses) {
  JobStore store(database());
  store.insert_accepted(job("a"), 10);
  EXPECT_FALSE(store.mark_successful("a", "done"));  // accepted -> successful is not allowed
  store.claim_next();
  EXPECT_TRUE(store.mark_successful("a", "done"));
  EXPECT_FALSE(store.mark_failed("a", {FailureReason::internal, "late"}));
  const auto found = store.find("a", std::nullopt);
  EXPECT_EQ(found->status, JobStatus::successful);
  EXPECT_FALSE(found->finished.empty());
  EXPECT_FALSE(found->failure);
}

TEST_F(JobStoreTest, SuccessfulJobKeepsItsWarningsAcrossARestart) {
  const std::vector<Warning> warnings = {
      {"energy_balance", "the energy account closes to 2 %"},
      {"csph_fallbacks", "3 particle-steps used the plain gradient (det M \u2248 0)"}};
  {
    JobStore store(database());
    store.insert_accepted(job("warned"), 10);
    store.insert_accepted(job("quiet"), 10);
    store.claim_next();
    store.claim_next();
    EXPECT_TRUE(store.mark_successful("warned", "finished with 2 warnings", warnings));
    EXPECT_TRUE(store.mark_successful("quiet", "finished"));
  }
  JobStore store(database());  // a new process on the same file
  const auto warned = store.find("warned", std::nullopt);
  ASSERT_EQ(warned->warnings.size(), 2u);
  for (std::size_t i = 0; i < warnings.size(); ++i) {
    EXPECT_EQ(warned->warnings[i].code, warnings[i].code);
    EXPECT_EQ(warned->warnings[i].message, warnings[i].message);
  }
  EXPECT_EQ(warned->message, "finished with 2 warnings");
  EXPECT_EQ(warned->status, JobStatus::successful);
  EXPECT_TRUE(store.find("quiet", std::nullopt)->warnings.empty());
  // Listing reads the same column.
  JobQuery successful;
  successful.statuses = {JobStatus::successful};
  const JobPage page = store.list(successful);
  ASSERT_EQ(page.jobs.size(), 2u);
  EXPECT_EQ(page.jobs[1].id, "warned");
  EXPECT_EQ(page.jobs[1].warnings.at(1).code, "csph_fallbacks");
  // A later dismissal (which deletes the files) keeps the record of what the run said.
  store.dismiss("warned", "by test");
  EXPECT_EQ(store.find("warned", std::nullopt)->warnings.size(), 2u);
}

TEST_F(JobStoreTest, ProgressIsRecordedOnlyWhileRunning) {
  JobStore store(database());
  store.insert_accepted(job("a"), 10);
  store.record_progress("a", {"gravity", 1.0, 25.0, 10, 3.0});
  EXPECT_EQ(store.find("a", std::nullopt)->progress.step, 0);
  store.claim_next();
  store.record_progress("a", {"shaking", 12.5, 25.0, 100, 4.0});
  const auto found = store.find("a", std::nullopt);
  EXPECT_EQ(found->progress.stage, "shaking");
  EXPECT_EQ(found->progress.step, 100);
  EXPECT_EQ(found->progress.simulated_time_s, 12.5);
  EXPECT_EQ(found->progress.eta_s, 4.0);
}

TEST_F(JobStoreTest, DismissIsIdempotentAndRecordsTheCancellation) {
  JobStore store(database());
  store.insert_accepted(job("a"), 10);
  EXPECT_EQ(store.dismiss("a", "by test"), JobStatus::accepted);
  EXPECT_EQ(store.dismiss("a", "again"), JobStatus::dismissed);
  EXPECT_FALSE(store.dismiss("nope", ""));
  const auto found = store.find("a", std::nullopt);
  EXPECT_EQ(found->status, JobStatus::dismissed);
  ASSERT_TRUE(found->failure);
  EXPECT_EQ(found->failure->reason, FailureReason::cancelled);
  EXPECT_FALSE(store.claim_next());  // a dismissed job never runs
}

TEST_F(JobStoreTest, RecoveryRequeuesInterruptedJobsUntilTheAttemptLimit) {
  {
    JobStore store(database());
    store.insert_accepted(job("a"), 10);
    store.claim_next();
    store.record_progress("a", {"shaking", 12.5, 25.0, 100, 4.0});
  }  // the "crash": the job is left running
  for (int attempt = 2; attempt <= 3; ++attempt) {
    JobStore store(database());
    const auto report = store.recover_interrupted(3);
    EXPECT_EQ(report.requeued, 1);
    const auto found = store.find("a", std::nullopt);
    EXPECT_EQ(found->status, JobStatus::accepted);
    EXPECT_EQ(found->attempt, attempt);
    EXPECT_EQ(found->progress.step, 0);
    EXPECT_TRUE(found->started.empty());
    store.claim_next();
  }
  JobStore store(database());
  const auto report = store.recover_interrupted(3);
  EXPECT_EQ(report.failed, 1);
  const auto found = store.find("a", std::nullopt);
  EXPECT_EQ(found->status, JobStatus::failed);
  ASSERT_TRUE(found->failure);
  EXPECT_EQ(found->failure->reason, FailureReason::interrupted);
}

TEST_F(JobStoreTest, ListPagesNewestFirstWithACursor) {
  JobStore store(database());
  for (int i = 0; i < 5; ++i) store.insert_accepted(job(std::to_string(i) + "job"), 10);
  JobQuery query;
  query.limit = 2;
  std::vector<std::string> seen;
  for (;;) {
    const JobPage page = store.list(query);
    for (const auto& listed : page.jobs) seen.push_back(listed.id);
    if (!page.next_cursor) break;
    query.before_sequence = page.next_cursor;
  }
  EXPECT_EQ(seen, (std::vector<std::string>{"4job", "3job", "2job", "1job", "0job"}));
}

TEST_F(JobStoreTest, ListFiltersByStatusAndTag) {
  JobStore store(database());
  store.insert_accepted(job("a", "", {{"site", "north"}}), 10);
  store.insert_accepted(job("b", "", {{"site", "south"}}), 10);
  store.insert_accepted(job("c", "", {{"batch", "7"}}), 10);
  store.claim_next();  // a runs
  JobQuery by_status;
  by_status.statuses = {JobStatus::accepted};
  EXPECT_EQ(store.list(by_status).jobs.size(), 2u);
  JobQuery by_tag_value;
  by_tag_value.tags = {{"site", std::string("south")}};
  ASSERT_EQ(store.list(by_tag_value).jobs.size(), 1u);
  EXPECT_EQ(store.list(by_tag_value).jobs[0].id, "b");
  JobQuery by_tag_key;
  by_tag_key.tags = {{"site", std::nullopt}};
  EXPECT_EQ(store.list(by_tag_key).jobs.size(), 2u);
}

TEST_F(JobStoreTest, CountsByStatus) {
  JobStore store(database());
  store.insert_accepted(job("a"), 10);
  store.insert_accepted(job("b"), 10);
  store.claim_next();
  const auto counts = store.count_by_status();
  EXPECT_EQ(counts.at(JobStatus::accepted), 1);
  EXPECT_EQ(counts.at(JobStatus::running), 1);
  EXPECT_EQ(counts.at(JobStatus::successful), 0);
}

TEST_F(JobStoreTest, DatabaseIsWalWithTheSchemaVersion) {
  { JobStore store(database()); }
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(database().c_str(), &db), SQLITE_OK);
  const auto single_text = [db](const char* sql) {
    sqlite3_stmt* statement = nullptr;
    sqlite3_prepare_v2(db, sql, -1, &statement, nullptr);
    sqlite3_step(statement);
    std::string text = reinterpret_cast<const char*>(sqlite3_column_text(statement, 0));
    sqlite3_finalize(statement);
    return text;
  };
  EXPECT_EQ(single_text("PRAGMA journal_mode"), "wal");
  EXPECT_EQ(single_text("PRAGMA user_version"), std::to_string(JobStore::kSchemaVersion));
  sqlite3_exec(db, "PRAGMA user_version = 99", nullptr, nullptr, nullptr);
  sqlite3_close(db);
  EXPECT_THROW(JobStore{database()}, std::runtime_error);  // written by a newer slopesph
}

// A file written by schema version 1 (before warnings): the version-1 table as it was released.
TEST_F(JobStoreTest, MigratesAVersion1DatabaseKeepingItsJobs) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(database().c_str(), &db), SQLITE_OK);
  const char* const version_1 = R"sql(
CREATE TABLE jobs (
  sequence INTEGER PRIMARY KEY, id TEXT NOT NULL UNIQUE, owner TEXT NOT NULL,
  status TEXT NOT NULL
    CHECK (status IN ('accepted', 'running', 'successful', 'failed', 'dismissed')),
  message TEXT NOT NULL, scenario TEXT NOT NULL, tags TEXT NOT NULL, created TEXT NOT NULL,
  started TEXT, finished TEXT, updated TEXT NOT NULL, stage TEXT,
  simulated_time_s REAL NOT NULL DEFAULT 0, total_time_s REAL NOT NULL,
  step INTEGER NOT NULL DEFAULT 0, eta_s REAL, attempt INTEGER NOT NULL DEFAULT 1,
  failure_reason TEXT, failure_detail TEXT
) STRICT;
CREATE INDEX jobs_by_status ON jobs (status, sequence);
CREATE INDEX jobs_by_owner ON jobs (owner, sequence);
INSERT INTO jobs (id, owner, status, message, scenario, tags, created, started, finished,
                  updated, stage, simulated_time_s, total_time_s, step)
  VALUES ('old', '', 'successful', 'finished', '{"steps": 1}', '{}', '2026-01-01T00:00:00.000Z',
          '2026-01-01T00:00:01.000Z', '2026-01-01T00:00:02.000Z', '2026-01-01T00:00:02.000Z',
          'done', 25.0, 25.0, 40);
PRAGMA user_version = 1;
)sql";
  ASSERT_EQ(sqlite3_exec(db, version_1, nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(db);

  JobStore store(database());
  const auto old = store.find("old", std::nullopt);
  ASSERT_TRUE(old);
  EXPECT_EQ(old->status, JobStatus::successful);
  EXPECT_EQ(old->progress.step, 40);
  EXPECT_TRUE(old->warnings.empty());
  store.insert_accepted(job("new"), 10);
  store.claim_next();
  EXPECT_TRUE(store.mark_successful("new", "finished with 1 warning", {{"w", "text"}}));
  EXPECT_EQ(store.find("new", std::nullopt)->warnings.at(0).message, "text");
}

TEST_F(JobStoreTest, TwoStoresOnOneFileDoNotReportLocked) {
  JobStore first(database());
  JobStore second(database());
  for (int i = 0; i < 20; ++i) {
    ASSERT_TRUE(first.insert_accepted(job(std::to_string(i) + "f"), 100));
    ASSERT_TRUE(second.insert_accepted(job(std::to_string(i) + "s"), 100));
  }
  EXPECT_EQ(first.count_by_status().at(JobStatus::accepted), 40);
}

}  // namespace
}  // namespace slopesph::service
