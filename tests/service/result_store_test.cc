// The result files: partial directories, publishing all of a job's files at once, removal, the
// start-up sweep.
#include "server/service/result_store.h"

#include <gtest/gtest.h>

#include <atomic>
#include <fstream>
#include <thread>

#include "tests/service/service_test_support.h"

namespace slopesph::service {
namespace {

namespace fs = std::filesystem;

const char* const kNames[] = {"result.h5", "result.xdmf", "summary.json"};
const std::string kContent(4096, 'x');  // big enough that a half-written file would show

void write_files(const fs::path& directory) {
  for (const char* name : kNames) std::ofstream(directory / name, std::ios::binary) << kContent;
}

class ResultStoreTest : public ::testing::Test {
 protected:
  void TearDown() override { fs::remove_all(directory_); }
  // A run of `id` that wrote its files and was published.
  void publish_run(const std::string& id) {
    write_files(results_.fresh_partial(id));
    results_.publish(id);
  }
  bool has_files(const std::string& id) const { return fs::exists(results_.file(id, kNames[0])); }

  fs::path directory_ = testing::scratch_directory("results");
  ResultStore results_{directory_ / "jobs"};
};

TEST_F(ResultStoreTest, APartialRunIsNotPublished) {
  const fs::path partial = results_.fresh_partial("a");
  write_files(partial);
  EXPECT_FALSE(has_files("a"));
  EXPECT_TRUE(fs::is_empty(results_.fresh_partial("a")));  // a new attempt starts empty
}

TEST_F(ResultStoreTest, PublishMovesTheFilesIntoPlace) {
  const fs::path partial = results_.fresh_partial("a");
  write_files(partial);
  results_.publish("a");
  for (const char* name : kNames) {
    EXPECT_EQ(fs::file_size(results_.file("a", name)), kContent.size());
  }
  EXPECT_FALSE(fs::exists(partial));
}

// A reader polling the published place of each job sees none of its files or all of them, whole.
TEST_F(ResultStoreTest, AReaderSeesAllOfAJobsFilesOrNone) {
  constexpr int kJobs = 200;
  std::atomic<bool> done{false};
  std::atomic<int> torn{0}, seen{0};
  std::thread reader([&] {
    while (!done) {
      for (int job = 0; job < kJobs; ++job) {
        const std::string id = std::to_string(job);
        if (!has_files(id)) continue;  // published files stay: the rest must be there already
        ++seen;
        for (const char* name : kNames) {
          std::error_code error;
          if (fs::file_size(results_.file(id, name), error) != kContent.size()) ++torn;
        }
      }
    }
  });
  for (int job = 0; job < kJobs; ++job) publish_run(std::to_string(job));
  done = true;
  reader.join();
  EXPECT_EQ(torn, 0);
  EXPECT_GT(seen, 0);
}

TEST_F(ResultStoreTest, PublishReplacesAnEarlierAttemptsFiles) {
  publish_run("a");
  const fs::path partial = results_.fresh_partial("a");
  std::ofstream(partial / "summary.json") << "{}";
  results_.publish("a");
  EXPECT_FALSE(has_files("a"));
  EXPECT_EQ(fs::file_size(results_.file("a", "summary.json")), 2u);
}

TEST_F(ResultStoreTest, RemoveDeletesPublishedAndPartialFiles) {
  publish_run("a");
  const fs::path partial = results_.fresh_partial("a");
  results_.remove("a");
  EXPECT_FALSE(has_files("a"));
  EXPECT_FALSE(fs::exists(partial));
}

TEST_F(ResultStoreTest, RemoveOfAJobWithoutFilesIsHarmless) {
  EXPECT_NO_THROW(results_.remove("never-ran"));  // not even the root exists yet
  publish_run("a");
  EXPECT_NO_THROW(results_.remove("never-ran"));
  EXPECT_TRUE(has_files("a"));
}

TEST_F(ResultStoreTest, SweepKeepsOnlyTheFilesOfSuccessfulJobs) {
  publish_run("successful");
  publish_run("dismissed");
  const fs::path interrupted = results_.fresh_partial("interrupted");
  const fs::path rerun = results_.fresh_partial("successful");
  results_.sweep([](const std::string& id) { return id == "successful"; });
  EXPECT_TRUE(has_files("successful"));
  EXPECT_FALSE(has_files("dismissed"));
  EXPECT_FALSE(fs::exists(interrupted));
  EXPECT_FALSE(fs::exists(rerun));
}

// A queued job's partial directory holds the checkpoint its next run resumes from.
TEST_F(ResultStoreTest, SweepKeepsThePartialFilesOfQueuedJobs) {
  const fs::path queued = results_.fresh_partial("queued");
  std::ofstream(queued / "checkpoint.h5") << "state";
  const fs::path failed = results_.fresh_partial("failed");
  results_.sweep([](const std::string&) { return false; },
                 [](const std::string& id) { return id == "queued"; });
  EXPECT_TRUE(fs::exists(queued / "checkpoint.h5"));
  EXPECT_FALSE(fs::exists(failed));
  // The next run gets it as it is.
  EXPECT_EQ(results_.resumable_partial("queued"), queued);
  EXPECT_TRUE(fs::exists(queued / "checkpoint.h5"));
  EXPECT_TRUE(fs::is_directory(results_.resumable_partial("new")));
}

TEST_F(ResultStoreTest, SweepOfAFreshDataDirectoryCreatesTheRoot) {
  const ResultStore fresh(directory_ / "new" / "jobs");
  fresh.sweep([](const std::string&) { return false; });
  EXPECT_TRUE(fs::is_directory(directory_ / "new" / "jobs"));
}

}  // namespace
}  // namespace slopesph::service
