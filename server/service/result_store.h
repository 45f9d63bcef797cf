// The result files of the jobs, under one root (DATA/jobs): a run writes into ID.partial/, which
// is renamed to ID/ when it succeeds, so a reader sees all of a job's files or none. Files exist
// only for successful jobs; whatever else a crash leaves behind, the start-up sweep removes.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

namespace slopesph::service {

class ResultStore {
 public:
  explicit ResultStore(std::filesystem::path root);

  // An empty directory for a run of job `id`, replacing what an earlier attempt left there.
  std::filesystem::path fresh_partial(const std::string& id) const;
  // The directory for a run of job `id` with what an earlier attempt left there (its checkpoint,
  // which the run resumes from; results::run_job removes whatever else it cannot use).
  std::filesystem::path resumable_partial(const std::string& id) const;
  // Moves the run's partial directory to its published place and makes the rename durable,
  // before the job may be marked successful.
  void publish(const std::string& id) const;
  // Removes the job's published and partial files; nothing to remove is fine. Best effort: files
  // left by a failure here cannot be downloaded (the job is no longer successful) and the next
  // start-up's sweep retries.
  void remove(const std::string& id) const;
  // Where a published job's file is (nothing there for a job without results).
  std::filesystem::path file(const std::string& id, const std::string& name) const;

  // At start-up, before any run: removes the partial directories of jobs that `is_queued` says
  // are not (a queued job's holds the checkpoint its next run resumes from), and the published
  // files of jobs that `is_successful` says are not (a crash between a dismissal and the removal
  // of the files, or between publishing and marking the job successful).
  using JobPredicate = std::function<bool(const std::string& id)>;
  void sweep(const JobPredicate& is_successful,
             const JobPredicate& is_queued = [](const std::string&) { return false; }) const;

 private:
  std::filesystem::path partial_directory(const std::string& id) const;
  std::filesystem::path published_directory(const std::string& id) const;

  std::filesystem::path root_;
};

}  // namespace slopesph::service
