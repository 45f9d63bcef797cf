// The job store: every SQL statement of the service, the schema and its versions, and the one
// table of allowed status transitions. Thread-safe (one connection behind a mutex: the service's
// write rate is a few rows a second, and one connection cannot deadlock against itself).
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "server/service/callback.h"
#include "server/service/job.h"
#include "server/service/sqlite_db.h"

namespace slopesph::service {

struct NewJob {
  std::string id;
  std::string owner;
  std::string scenario_json;
  std::map<std::string, std::string> tags;
  double total_time_s = 0.0;
  std::string name;  // the scenario's, "" when it has none
  std::optional<SweepMembership> sweep{};
  // Its callbacks (the execute request's subscriber), kept with the job.
  std::optional<Subscriber> subscriber{};
};

// What a submission with an Idempotency-Key came to.
struct Submission {
  enum class Outcome {
    created,     // a new job, the key remembered with it for 24 h
    replayed,    // the key and the same scenario within 24 h: the original job
    key_reused,  // the key within 24 h with another scenario: nothing done
    queue_full,  // a new job, but the queue is full: nothing done
  };
  Outcome outcome;
  std::optional<JobRecord> job;  // created, replayed or the key's job (key_reused)
};

// A sweep as submitted: its members are inserted with it (NewJob::sweep set).
struct NewSweep {
  std::string id;
  std::string owner;
  std::string name;
  std::map<std::string, std::string> tags;
  std::string combine;       // grid | zip
  nlohmann::json varied;     // [{"pointer": ..., "values": [...]}, ...]
  std::string request_json;  // the sweep document as sent, canonical: what a replay must match
};

struct SweepRecord {
  std::int64_t sequence = 0;
  std::string id;
  std::string owner;
  std::string name;
  std::map<std::string, std::string> tags;
  std::string combine;
  nlohmann::json varied;
  std::int64_t member_count = 0;
  std::string created;
};

// What a sweep submission came to (Submission::Outcome's cases, for the whole sweep).
struct SweepSubmission {
  Submission::Outcome outcome;
  std::optional<SweepRecord> sweep;  // created, replayed or the key's sweep (key_reused)
  std::int64_t queued = 0;           // jobs waiting when the queue was full
};

struct SweepPage {
  std::vector<SweepRecord> sweeps;  // newest first
  std::int64_t matched = 0;
};

struct JobQuery {
  std::optional<std::string> owner;  // nullopt: every owner
  std::vector<JobStatus> statuses;   // empty: any
  std::vector<std::pair<std::string, std::optional<std::string>>>
      tags;  // key[, value], all must hold
  // Created within [created_from, created_to], RFC 3339 UTC as stored (rfc3339_now's form).
  std::optional<std::string> created_from, created_to;
  // Duration from start to end (or to now while running), seconds; a job not started has none.
  std::optional<double> min_duration_s, max_duration_s;
  std::optional<std::string> sweep_id;  // only the members of this sweep
  bool no_process_matches = false;  // a processID filter that names no process of ours
  int limit = 50;
  std::optional<std::int64_t> before_sequence;  // the cursor: jobs older than this one
};

struct JobPage {
  std::vector<JobRecord> jobs;  // newest first
  std::optional<std::int64_t> next_cursor;
  std::int64_t matched = 0;  // every job the filters match, on all pages
};

struct RecoveryReport {
  int requeued = 0;
  int failed = 0;
};

// A job handed to Slurm: `started` once Slurm has started it (running), before that pending
// (accepted, its status says so).
struct SlurmJob {
  std::string id, slurm_job_id;
  bool started = false;
  bool operator==(const SlurmJob&) const = default;
};

// Why a job is claimed: to run it now (its start's callbacks go out), or to hand it to Slurm,
// which starts it later (mark_slurm_started sends them then).
enum class Claim { to_run, to_submit };

class JobStore {
 public:
  static constexpr int kSchemaVersion = 7;

  // Opens DIR/jobs.sqlite3, creating or migrating the schema. Throws if the file was written by a
  // newer version of the service.
  explicit JobStore(const std::filesystem::path& database_file);

  // Inserts an accepted job unless `max_queued` jobs already wait; nullopt when the queue is full.
  std::optional<JobRecord> insert_accepted(const NewJob& job, int max_queued);
  // The same under the client's Idempotency-Key `key` (per owner): in one transaction with the
  // key's lookup, so two submissions with one key at once make one job. The scenario is compared
  // in its normalized form, so the same document sent again matches whatever its layout.
  Submission insert_once(const NewJob& job, const std::string& key, int max_queued);
  std::optional<JobRecord> find(const std::string& id,
                                const std::optional<std::string>& owner) const;
  JobPage list(const JobQuery& query) const;

  // accepted -> running for the oldest accepted job not in Slurm, atomically; nullopt when none
  // waits.
  std::optional<JobRecord> claim_next(Claim claim = Claim::to_run);
  // Progress of a running job; ignored once the job is no longer running. `message` is the
  // status's message while it runs ("": the stage; a strength-reduction run's trial and factor).
  void record_progress(const std::string& id, const JobProgress& progress,
                       const std::string& message = "");
  // running -> successful, with the run's warnings (kept across restarts like every field).
  bool mark_successful(const std::string& id, const std::string& message,
                       const std::vector<Warning>& warnings = {});
  bool mark_failed(const std::string& id, const Failure& failure);
  // running -> accepted with the same attempt: the server stopped it on purpose.
  bool requeue_after_shutdown(const std::string& id);
  // Returns the status before dismissal, nullopt if there is no such job; idempotent.
  std::optional<JobStatus> dismiss(const std::string& id, const std::string& detail);
  // Jobs left `running` by a crash: back to accepted with attempt + 1, or failed/interrupted
  // once `max_attempts` have been used. `keep_slurm_jobs`: those handed to Slurm stay running
  // (the Slurm executor finds them again); a job queued again forgets its Slurm job.
  RecoveryReport recover_interrupted(int max_attempts, bool keep_slurm_jobs = false);

  // The Slurm executor's (job_store_slurm.cc). After sbatch: the claimed (running) job is
  // accepted again, pending in Slurm as `slurm_job_id`, until Slurm starts it; false when the job
  // is no longer running (dismissed meanwhile).
  bool attach_slurm_job(const std::string& id, const std::string& slurm_job_id);
  // Jobs handed to Slurm, pending there (accepted) or started (running), oldest first.
  std::vector<SlurmJob> slurm_jobs() const;
  // A pending job's message (squeue's reason in it); written only when it changes.
  void note_slurm_pending(const std::string& id, const std::string& message);
  // accepted -> running: Slurm started the job (its start's callbacks queued); false when it is
  // no longer pending in Slurm.
  bool mark_slurm_started(const std::string& id, const std::string& message);
  // Running jobs with no Slurm job stored (claimed, perhaps submitted, when the service stopped).
  std::vector<std::string> running_without_slurm_job() const;
  // The Slurm job of a job, whatever its status; nullopt when it has none.
  std::optional<std::string> slurm_job_of(const std::string& id) const;

  std::map<JobStatus, std::int64_t> count_by_status() const;
  // Whether running jobs count against `max_queued` as the accepted ones do (the Slurm
  // executor's: every job not ended waits in Slurm's queue). Set once, before any insert.
  void count_running_as_waiting(bool yes) { running_waits_ = yes; }

  // Inserts the sweep and all its members, or nothing: when the queue has no room for every
  // member, or (with an Idempotency-Key `key`) when the key already stands for a sweep.
  SweepSubmission insert_sweep(const NewSweep& sweep, const std::vector<NewJob>& members,
                               const std::optional<std::string>& key, int max_queued);
  std::optional<SweepRecord> find_sweep(const std::string& id,
                                        const std::optional<std::string>& owner) const;
  // Its members in index order, without their scenarios (megabytes each, and not needed).
  std::vector<JobRecord> sweep_members(const std::string& id) const;
  SweepPage list_sweeps(const std::optional<std::string>& owner, int limit) const;
  // Callbacks (job_store_callbacks.cc). A transition that has a callback (a run starts, the job
  // ends) queues its deliveries in the transition's own transaction, so none is lost to a crash.
  // Pending deliveries due by `now_unix_s`, soonest first, at most `limit`; a delivery waits
  // while an older one of its job to the same URI is pending, so that one receiver sees a
  // job's events in order.
  std::vector<CallbackDelivery> due_callbacks(double now_unix_s, int limit) const;
  void record_callback_attempt(std::int64_t delivery_id, const CallbackAttempt& attempt);

 private:
  struct Transition;
  // The insert of insert_accepted, inside the caller's transaction (not committed here).
  std::optional<JobRecord> insert_in(WriteTransaction& transaction, const NewJob& job,
                                     int max_queued);
  bool apply(const std::string& id, const Transition& transition);
  // The sweep the owner's key stands for within 24 h, forgetting an older one; in the caller's
  // transaction.
  std::optional<SweepRecord> sweep_for_key(const std::string& owner, const std::string& key,
                                           std::string& request_json);
  // The job as stored, for a caller that holds the lock (find() takes it).
  std::optional<JobRecord> read_job(const std::string& id) const;
  void insert_subscription(const std::string& job_id, const Subscriber& subscriber);
  // Whether the job was submitted with this subscriber (or, both nullopt, with none): an
  // Idempotency-Key replay must match the whole request, callbacks included.
  bool same_subscription(const std::string& job_id,
                         const std::optional<Subscriber>& subscriber) const;
  // The deliveries of `event` for the job, inside the caller's transaction.
  void queue_callbacks(const std::string& job_id, CallbackEvent event);
  void migrate();
  // The jobs that count against `max_queued`, for a caller that holds the lock.
  std::int64_t waiting_jobs() const;

  bool running_waits_ = false;
  mutable std::mutex mutex_;
  mutable Database db_;
};

}  // namespace slopesph::service
