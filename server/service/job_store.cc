#include "server/service/job_store.h"
#include "server/service/job_store_rows.h"

#include <initializer_list>
#include <iterator>
#include <stdexcept>
#include <variant>

#include <nlohmann/json.hpp>

namespace slopesph::service {
namespace store_rows {

const char* const kColumns =
    "sequence, id, owner, status, message, scenario, tags, created, started, finished, updated, "
    "stage, simulated_time_s, total_time_s, step, eta_s, attempt, failure_reason, failure_detail, "
    "warnings, name, sweep_id, sweep_index, varied";

// A column the store wrote as JSON, decoded by `decode`; when that fails (an edited or damaged
// row), an empty value and a note in job.unreadable instead of an exception.
template <typename Value, typename Decode>
Value decode_column(const Statement& row, int column, const char* name, Decode decode,
                    JobRecord& job) {
  try {
    return decode(nlohmann::json::parse(row.text(column)));
  } catch (const nlohmann::json::exception& error) {
    job.unreadable += std::string(job.unreadable.empty() ? "" : "; ") + "its " + name +
                      " are not the JSON the store writes (" + error.what() + ")";
    return Value{};
  }
}

JobRecord read_record(const Statement& row) {
  JobRecord job;
  job.sequence = row.integer(0);
  job.id = row.text(1);
  job.owner = row.text(2);
  job.status = parse_status(row.text(3)).value_or(JobStatus::failed);
  job.message = row.text(4);
  job.scenario_json = row.text(5);
  using Tags = std::map<std::string, std::string>;
  job.tags = decode_column<Tags>(
      row, 6, "tags", [](const nlohmann::json& j) { return j.get<Tags>(); }, job);
  job.created = row.text(7);
  job.started = row.text(8);
  job.finished = row.text(9);
  job.updated = row.text(10);
  job.progress.stage = row.text(11);
  job.progress.simulated_time_s = row.real(12);
  job.progress.total_time_s = row.real(13);
  job.progress.step = row.integer(14);
  if (!row.is_null(15)) job.progress.eta_s = row.real(15);
  job.attempt = static_cast<int>(row.integer(16));
  if (!row.is_null(17)) {
    job.failure =
        Failure{parse_reason(row.text(17)).value_or(FailureReason::internal), row.text(18)};
  }
  job.warnings = decode_column<std::vector<Warning>>(
      row, 19, "warnings", [](const nlohmann::json& j) { return warnings_from_json(j); }, job);
  job.name = row.text(20);
  if (!row.is_null(21)) {
    SweepMembership sweep{row.text(21), static_cast<int>(row.integer(22)), {}};
    sweep.varied = decode_column<nlohmann::json>(
        row, 23, "varied values", [](const nlohmann::json& j) { return j; }, job);
    job.sweep = std::move(sweep);
  }
  return job;
}

}  // namespace store_rows

namespace {

using store_rows::kColumns;
using store_rows::read_record;


// The same, qualified, for a query that joins another table to jobs.
const char* const kJoinedColumns =
    "jobs.sequence, jobs.id, jobs.owner, jobs.status, jobs.message, jobs.scenario, jobs.tags, "
    "jobs.created, jobs.started, jobs.finished, jobs.updated, jobs.stage, jobs.simulated_time_s, "
    "jobs.total_time_s, jobs.step, jobs.eta_s, jobs.attempt, jobs.failure_reason, "
    "jobs.failure_detail, jobs.warnings, jobs.name, jobs.sweep_id, jobs.sweep_index, jobs.varied";

// The state machine of a job, in one place: the statuses a job may enter `to` from.
std::vector<JobStatus> allowed_sources(JobStatus to) {
  switch (to) {
    case JobStatus::accepted:
      return {JobStatus::running};  // re-queued after a shutdown or a crash
    case JobStatus::running:
      return {JobStatus::accepted};
    case JobStatus::successful:
    case JobStatus::failed:
      return {JobStatus::running};
    case JobStatus::dismissed:
      return {JobStatus::accepted, JobStatus::running, JobStatus::successful, JobStatus::failed};
  }
  return {};
}

std::string sql_status_list(const std::vector<JobStatus>& statuses) {
  std::string list;
  for (const JobStatus status : statuses) {
    list += list.empty() ? "'" : ", '";
    list += status_name(status);
    list += "'";
  }
  return "(" + list + ")";
}


// The WHERE clause of a job query (every condition but the page cursor) and its parameters, in
// the order of their `?`.
struct JobFilter {
  std::string where = "1";
  std::vector<std::variant<std::string, double>> values;

  void add(const std::string& condition) { where += " AND " + condition; }
  void bind(Statement& statement) const {
    for (std::size_t i = 0; i < values.size(); ++i) {
      std::visit([&](const auto& value) { statement.bind(static_cast<int>(i) + 1, value); },
                 values[i]);
    }
  }
};

// A job's duration (OGC): from its start to its end, or to now while it runs; NULL before it
// starts. The stored times are RFC 3339 UTC, which julianday() reads.
constexpr const char* kDurationSql =
    "((julianday(coalesce(nullif(finished, ''), strftime('%Y-%m-%dT%H:%M:%fZ', 'now'))) - "
    "julianday(nullif(started, ''))) * 86400.0)";

JobFilter job_filter(const JobQuery& query) {
  JobFilter filter;
  if (query.no_process_matches) filter.add("0");
  if (query.owner) {
    filter.add("owner = ?");
    filter.values.emplace_back(*query.owner);
  }
  if (!query.statuses.empty()) filter.add("status IN " + sql_status_list(query.statuses));
  if (query.sweep_id) {
    filter.add("sweep_id = ?");
    filter.values.emplace_back(*query.sweep_id);
  }
  for (const auto& [key, value] : query.tags) {
    filter.add(std::string("EXISTS (SELECT 1 FROM json_each(jobs.tags) WHERE key = ?") +
               (value ? " AND value = ?)" : ")"));
    filter.values.emplace_back(key);
    if (value) filter.values.emplace_back(*value);
  }
  if (query.created_from) {
    filter.add("created >= ?");
    filter.values.emplace_back(*query.created_from);
  }
  if (query.created_to) {
    filter.add("created <= ?");
    filter.values.emplace_back(*query.created_to);
  }
  if (query.min_duration_s) {
    filter.add(std::string(kDurationSql) + " >= ?");
    filter.values.emplace_back(*query.min_duration_s);
  }
  if (query.max_duration_s) {
    filter.add(std::string(kDurationSql) + " <= ?");
    filter.values.emplace_back(*query.max_duration_s);
  }
  return filter;
}

}  // namespace

// One status change: which fields it stamps. Applied only from allowed_sources(to).
struct JobStore::Transition {
  JobStatus to;
  std::string message;
  bool stamp_started = false;
  bool stamp_finished = false;
  bool reset_run = false;  // back in the queue: clear started, stage, progress
  int attempt_increment = 0;
  std::optional<Failure> failure;
  std::optional<std::vector<Warning>> warnings{};  // nullopt: keep the stored ones
};

JobStore::JobStore(const std::filesystem::path& database_file) : db_(database_file) { migrate(); }


std::optional<JobRecord> JobStore::insert_accepted(const NewJob& job, int max_queued) {
  std::lock_guard lock(mutex_);
  WriteTransaction transaction(db_);
  std::optional<JobRecord> record = insert_in(transaction, job, max_queued);
  if (record) transaction.commit();
  return record;
}

Submission JobStore::insert_once(const NewJob& job, const std::string& key, int max_queued) {
  std::lock_guard lock(mutex_);
  WriteTransaction transaction(db_);
  // Keys live 24 h: the cutoff in the stored form (RFC 3339, milliseconds, UTC), which sorts as
  // it reads.
  auto earlier = db_.prepare(std::string("SELECT ") + kJoinedColumns +
                             " FROM idempotency_keys k JOIN jobs ON jobs.id = k.job_id WHERE "
                             "k.owner = ?1 AND k.key = ?2 AND "
                             "k.created > strftime('%Y-%m-%dT%H:%M:%fZ', 'now', '-1 day')");
  earlier.bind(1, job.owner).bind(2, key);
  if (earlier.step()) {
    JobRecord original = read_record(earlier);
    const bool same = original.scenario_json == job.scenario_json &&
                      same_subscription(original.id, job.subscriber);
    return {same ? Submission::Outcome::replayed : Submission::Outcome::key_reused,
            std::move(original)};
  }
  auto expired = db_.prepare("DELETE FROM idempotency_keys WHERE owner = ?1 AND key = ?2");
  expired.bind(1, job.owner).bind(2, key);
  expired.run();
  std::optional<JobRecord> record = insert_in(transaction, job, max_queued);
  if (!record) return {Submission::Outcome::queue_full, std::nullopt};
  auto remember = db_.prepare(
      "INSERT INTO idempotency_keys (owner, key, job_id, created) VALUES (?1, ?2, ?3, ?4)");
  remember.bind(1, job.owner).bind(2, key).bind(3, record->id).bind(4, record->created);
  remember.run();
  transaction.commit();
  return {Submission::Outcome::created, std::move(record)};
}

std::int64_t JobStore::waiting_jobs() const {
  auto queued = db_.prepare(running_waits_
                                ? "SELECT count(*) FROM jobs WHERE status IN ('accepted', 'running')"
                                : "SELECT count(*) FROM jobs WHERE status = 'accepted'");
  queued.step();
  return queued.integer(0);
}

std::optional<JobRecord> JobStore::insert_in(WriteTransaction&, const NewJob& job, int max_queued) {
  if (waiting_jobs() >= max_queued) return std::nullopt;
  const std::string now = rfc3339_now();
  auto insert = db_.prepare(
      std::string("INSERT INTO jobs (id, owner, status, message, scenario, tags, created, updated, "
                  "total_time_s, name, sweep_id, sweep_index, varied) VALUES "
                  "(?1, ?2, 'accepted', 'queued', ?3, ?4, ?5, ?5, ?6, ?7, ?8, ?9, ?10) "
                  "RETURNING ") +
      kColumns);
  insert.bind(1, job.id).bind(2, job.owner).bind(3, job.scenario_json);
  insert.bind(4, nlohmann::json(job.tags).dump()).bind(5, now).bind(6, job.total_time_s);
  insert.bind(7, job.name);
  if (job.sweep) {
    insert.bind(8, job.sweep->sweep_id).bind(9, std::int64_t{job.sweep->index});
    insert.bind(10, job.sweep->varied.dump());
  } else {
    insert.bind_null(8).bind_null(9).bind_null(10);
  }
  insert.step();
  JobRecord record = read_record(insert);
  insert.run();
  if (job.subscriber) insert_subscription(record.id, *job.subscriber);
  return record;
}

std::optional<JobRecord> JobStore::read_job(const std::string& id) const {
  auto query = db_.prepare(std::string("SELECT ") + kColumns + " FROM jobs WHERE id = ?1");
  query.bind(1, id);
  if (!query.step()) return std::nullopt;
  return read_record(query);
}

std::optional<JobRecord> JobStore::find(const std::string& id,
                                        const std::optional<std::string>& owner) const {
  static const std::string sql =
      std::string("SELECT ") + kColumns + " FROM jobs WHERE id = ?1 AND (?2 IS NULL OR owner = ?2)";
  std::lock_guard lock(mutex_);
  const Database::Reused query = db_.reuse(sql);
  query->bind(1, id).bind(2, owner);
  if (!query->step()) return std::nullopt;
  return read_record(*query);
}

JobPage JobStore::list(const JobQuery& query) const {
  const JobFilter filter = job_filter(query);
  std::string sql = std::string("SELECT ") + kColumns + " FROM jobs WHERE " + filter.where;
  if (query.before_sequence) sql += " AND sequence < " + std::to_string(*query.before_sequence);
  sql += " ORDER BY sequence DESC LIMIT " + std::to_string(query.limit + 1);

  std::lock_guard lock(mutex_);
  auto statement = db_.prepare(sql);
  filter.bind(statement);
  JobPage page;
  while (statement.step()) page.jobs.push_back(read_record(statement));
  auto count = db_.prepare("SELECT count(*) FROM jobs WHERE " + filter.where);
  filter.bind(count);
  count.step();
  page.matched = count.integer(0);
  if (static_cast<int>(page.jobs.size()) > query.limit) {
    page.jobs.pop_back();
    page.next_cursor = page.jobs.back().sequence;
  }
  return page;
}

std::optional<JobRecord> JobStore::claim_next(Claim why) {
  std::lock_guard lock(mutex_);
  auto claim = db_.prepare(
      std::string("UPDATE jobs SET status = 'running', message = ?2, started = ?1, "
                  "updated = ?1 WHERE sequence = (SELECT sequence FROM jobs WHERE status IN ") +
      sql_status_list(allowed_sources(JobStatus::running)) +
      " AND slurm_job_id IS NULL ORDER BY sequence LIMIT 1) RETURNING " + kColumns);
  const std::string message = why == Claim::to_run ? "starting" : "submitting to Slurm";
  for (;;) {
    // The claim and, for a row that cannot be run, its failure commit together: a store error
    // between them cannot leave the job `running` with no worker.
    WriteTransaction transaction(db_);
    claim.bind(1, rfc3339_now()).bind(2, message);
    if (!claim.step()) return std::nullopt;
    JobRecord record = read_record(claim);
    claim.run();
    if (record.unreadable.empty()) {
      if (why == Claim::to_run) queue_callbacks(record.id, CallbackEvent::in_progress);
      transaction.commit();
      return record;
    }
    // Not runnable as stored: it fails with the reason instead of stopping every worker.
    apply(record.id, {.to = JobStatus::failed,
                      .message = "failed: internal",
                      .stamp_finished = true,
                      .failure = Failure{FailureReason::internal,
                                         "the stored job is unreadable: " + record.unreadable}});
    transaction.commit();
    claim.reset();
  }
}

void JobStore::record_progress(const std::string& id, const JobProgress& progress,
                               const std::string& message) {
  std::lock_guard lock(mutex_);
  auto update = db_.prepare(
      "UPDATE jobs SET stage = ?2, simulated_time_s = ?3, total_time_s = ?4, step = ?5, "
      "eta_s = ?6, message = ?7, updated = ?8 WHERE id = ?1 AND status = 'running'");
  update.bind(1, id).bind(2, progress.stage).bind(3, progress.simulated_time_s);
  update.bind(4, progress.total_time_s).bind(5, progress.step);
  if (progress.eta_s) {
    update.bind(6, *progress.eta_s);
  } else {
    update.bind_null(6);
  }
  update.bind(7, message.empty() ? progress.stage : message);
  update.bind(8, rfc3339_now());
  update.run();
}

bool JobStore::apply(const std::string& id, const Transition& transition) {
  auto update = db_.prepare(
      "UPDATE jobs SET status = ?2, message = ?3, updated = ?4, "
      "started = CASE WHEN ?5 THEN ?4 WHEN ?7 THEN NULL ELSE started END, "
      "finished = CASE WHEN ?6 THEN ?4 ELSE finished END, "
      "stage = CASE WHEN ?7 THEN NULL ELSE stage END, "
      "simulated_time_s = CASE WHEN ?7 THEN 0 ELSE simulated_time_s END, "
      "step = CASE WHEN ?7 THEN 0 ELSE step END, eta_s = CASE WHEN ?7 THEN NULL ELSE eta_s END, "
      "attempt = attempt + ?8, failure_reason = coalesce(?9, failure_reason), "
      "failure_detail = CASE WHEN ?9 IS NULL THEN failure_detail ELSE ?10 END, "
      "warnings = coalesce(?11, warnings) "
      "WHERE id = ?1 AND status IN " +
      sql_status_list(allowed_sources(transition.to)));
  update.bind(1, id).bind(2, std::string(status_name(transition.to))).bind(3, transition.message);
  update.bind(4, rfc3339_now()).bind(5, std::int64_t{transition.stamp_started});
  update.bind(6, std::int64_t{transition.stamp_finished})
      .bind(7, std::int64_t{transition.reset_run});
  update.bind(8, std::int64_t{transition.attempt_increment});
  if (transition.failure) {
    update.bind(9, std::string(reason_name(transition.failure->reason)));
    update.bind(10, transition.failure->detail);
  } else {
    update.bind_null(9).bind_null(10);
  }
  if (transition.warnings) {
    update.bind(11, warnings_to_json(*transition.warnings).dump());
  } else {
    update.bind_null(11);
  }
  update.run();
  const bool changed = db_.changes() > 0;
  // The job's end (a start has its own, in claim_next): a dismissal after the end has none.
  if (changed && transition.stamp_finished) {
    queue_callbacks(id, transition.to == JobStatus::successful ? CallbackEvent::success
                                                               : CallbackEvent::failed);
  }
  return changed;
}

bool JobStore::mark_successful(const std::string& id, const std::string& message,
                               const std::vector<Warning>& warnings) {
  std::lock_guard lock(mutex_);
  WriteTransaction transaction(db_);  // with its callbacks
  const bool changed = apply(id, {.to = JobStatus::successful,
                                  .message = message,
                                  .stamp_finished = true,
                                  .failure = {},
                                  .warnings = warnings});
  transaction.commit();
  return changed;
}

bool JobStore::mark_failed(const std::string& id, const Failure& failure) {
  std::lock_guard lock(mutex_);
  WriteTransaction transaction(db_);  // with its callbacks
  const bool changed = apply(id, {.to = JobStatus::failed,
                                  .message = std::string("failed: ") + reason_name(failure.reason),
                                  .stamp_finished = true,
                                  .failure = failure});
  transaction.commit();
  return changed;
}

bool JobStore::requeue_after_shutdown(const std::string& id) {
  std::lock_guard lock(mutex_);
  return apply(id, {.to = JobStatus::accepted,
                    .message = "queued again: the server stopped during the run",
                    .reset_run = true,
                    .failure = {}});
}

std::optional<JobStatus> JobStore::dismiss(const std::string& id, const std::string& detail) {
  std::lock_guard lock(mutex_);
  WriteTransaction transaction(db_);
  auto query = db_.prepare("SELECT status FROM jobs WHERE id = ?1");
  query.bind(1, id);
  if (!query.step()) return std::nullopt;
  const JobStatus before = parse_status(query.text(0)).value_or(JobStatus::failed);
  const bool was_unfinished = before == JobStatus::accepted || before == JobStatus::running;
  Transition transition{.to = JobStatus::dismissed,
                        .message = "dismissed",
                        .stamp_finished = was_unfinished,
                        .failure = {}};
  if (was_unfinished) transition.failure = Failure{FailureReason::cancelled, detail};
  apply(id, transition);
  transaction.commit();
  return before;
}

RecoveryReport JobStore::recover_interrupted(int max_attempts, bool keep_slurm_jobs) {
  std::lock_guard lock(mutex_);
  WriteTransaction transaction(db_);
  std::vector<std::pair<std::string, int>> interrupted;
  auto query = db_.prepare(
      "SELECT id, attempt FROM jobs WHERE status = 'running' AND (?1 = 0 OR slurm_job_id IS NULL)");
  query.bind(1, std::int64_t{keep_slurm_jobs});
  while (query.step()) interrupted.emplace_back(query.text(0), static_cast<int>(query.integer(1)));
  RecoveryReport report;
  for (const auto& [id, attempt] : interrupted) {
    if (attempt < max_attempts) {
      apply(id, {.to = JobStatus::accepted,
                 .message = "queued again after an interrupted run",
                 .reset_run = true,
                 .attempt_increment = 1,
                 .failure = {}});
      ++report.requeued;
    } else {
      const std::string detail =
          "the server stopped during the run " + std::to_string(attempt) + " times; giving up";
      apply(id, {.to = JobStatus::failed,
                 .message = "failed: interrupted",
                 .stamp_finished = true,
                 .failure = Failure{FailureReason::interrupted, detail}});
      ++report.failed;
    }
  }
  // Queued again, or (the local executor's) left to Slurm's pending ones: no Slurm job to follow.
  if (!keep_slurm_jobs) db_.execute("UPDATE jobs SET slurm_job_id = NULL WHERE status = 'accepted'");
  transaction.commit();
  return report;
}

std::map<JobStatus, std::int64_t> JobStore::count_by_status() const {
  std::map<JobStatus, std::int64_t> counts;
  for (const JobStatus status : kAllStatuses) counts[status] = 0;
  std::lock_guard lock(mutex_);
  auto query = db_.prepare("SELECT status, count(*) FROM jobs GROUP BY status");
  while (query.step()) {
    if (const auto status = parse_status(query.text(0))) counts[*status] = query.integer(1);
  }
  return counts;
}

}  // namespace slopesph::service
