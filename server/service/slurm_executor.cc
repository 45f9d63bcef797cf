#include "server/service/slurm_executor.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "server/service/slurm_commands.h"
#include "server/service/slurm_outcome.h"

namespace slopesph::service {

using namespace slurm;  // the client tools, the job folder's files, the outcome of a run

namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

std::optional<int> read_exit_code(const fs::path& path) {
  std::ifstream in(path);
  int code = 0;
  if (in >> code) return code;
  return std::nullopt;
}

// What went wrong, for the failure's detail: the run's last "slopesph run: ..." line (not a
// warning), or else the output's last line (the shell's, when slopesph could not start).
std::string last_error_line(const fs::path& output) {
  std::ifstream in(output);
  std::string from_run, last;
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    last = line;
    if (line.rfind("slopesph run: ", 0) == 0 && line.rfind("slopesph run: warning", 0) != 0)
      from_run = line;
  }
  return from_run.empty() ? last : from_run;
}

fs::path own_executable() {
  std::error_code error;
  const fs::path self = fs::read_symlink("/proc/self/exe", error);
  return error ? fs::path("slopesph") : self;
}

constexpr int kExitCodeGracePolls = 3;

// A pending job's status message: its Slurm id and squeue's reason (none just after sbatch).
std::string pending_message(const std::string& slurm_id, const std::string& reason) {
  std::string message = "pending in Slurm as job " + slurm_id;
  if (!reason.empty() && reason != "None") message += " (reason " + reason + ")";
  return message;
}

}  // namespace

SlurmExecutor::SlurmExecutor(JobStore& store, ResultStore& results, EventLog& log,
                             fs::path data_dir, SlurmOptions options)
    : store_(store),
      results_(results),
      log_(log),
      slurm_dir_(fs::absolute(data_dir) / "slurm"),
      options_(std::move(options)) {
  if (options_.slopesph.empty()) options_.slopesph = own_executable();
}

SlurmExecutor::~SlurmExecutor() { stop(); }

RecoveryReport SlurmExecutor::recover(JobStore& store, int max_attempts) {
  adopt_unrecorded(store);
  // Jobs with a Slurm job are followed again by the first poll; only those claimed but never
  // submitted are queued again.
  return store.recover_interrupted(max_attempts, /*keep_slurm_jobs=*/true);
}

void SlurmExecutor::adopt_unrecorded(JobStore& store) {
  // A stop between sbatch and storing its id left a Slurm job the store does not know: found by
  // its name, so that it is not run twice.
  std::vector<std::string> names;
  for (const std::string& id : store.running_without_slurm_job()) names.push_back("slopesph-" + id);
  try {
    for (const auto& [name, slurm_id] : unfinished_by_name(names)) {
      const std::string id = name.substr(std::string("slopesph-").size());
      if (store.attach_slurm_job(id, slurm_id))
        log_.job(id, "adopted", {{"slurm_job_id", slurm_id}});
    }
  } catch (const SlurmError& error) {
    log_.service("slurm error",
                 {{"while", "looking for unrecorded jobs"}, {"detail", error.what()}});
  }
}

void SlurmExecutor::start() {
  fs::create_directories(slurm_dir_);
  max_array_size_ = std::max(1, max_array_size().value_or(1001));
  std::lock_guard lock(mutex_);
  thread_ = std::thread([this] { loop(); });
}

void SlurmExecutor::stop() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void SlurmExecutor::notify_submitted() {
  {
    std::lock_guard lock(mutex_);
    submitted_ = true;
  }
  wake_.notify_all();
}

void SlurmExecutor::loop() {
  for (;;) {
    {
      std::lock_guard lock(mutex_);
      if (stopping_) return;
      submitted_ = false;
    }
    try {
      submit_queued();
      follow();
    } catch (const std::exception& error) {  // the store or the filesystem: try again next poll
      log_.service("slurm executor error", {{"detail", error.what()}});
    }
    std::unique_lock lock(mutex_);
    wake_.wait_for(lock, std::chrono::duration<double>(options_.poll_s),
                   [this] { return stopping_ || submitted_; });
  }
}

void SlurmExecutor::submit_queued() {
  // Claimed first, then submitted: a sweep's members (inserted together, so claimed together)
  // go as job arrays. At most kClaimBatch a pass, so that scenarios stay few in memory, and at
  // most the room --workers leaves in Slurm.
  constexpr std::size_t kClaimBatch = 1000;
  std::size_t room = kClaimBatch;
  if (options_.max_in_slurm > 0) {
    std::size_t in_slurm = store_.slurm_jobs().size();
    {
      std::lock_guard lock(mutex_);
      in_slurm += cancelling_.size();  // dismissed, but Slurm has not ended them yet
    }
    const auto limit = static_cast<std::size_t>(options_.max_in_slurm);
    room = std::min(room, limit > in_slurm ? limit - in_slurm : 0);
  }
  std::vector<JobRecord> alone;
  std::map<std::string, std::vector<JobRecord>> sweeps;
  for (std::size_t claimed = 0; claimed < room; ++claimed) {
    {
      std::lock_guard lock(mutex_);
      if (stopping_) break;
    }
    std::optional<JobRecord> job = store_.claim_next(Claim::to_submit);
    if (!job) break;
    if (job->sweep) {
      sweeps[job->sweep->sweep_id].push_back(std::move(*job));
    } else {
      alone.push_back(std::move(*job));
    }
  }
  for (const JobRecord& job : alone) submit(job);
  const auto size = static_cast<std::size_t>(max_array_size_);
  for (const auto& [sweep_id, members] : sweeps) {
    for (std::size_t first = 0; first < members.size(); first += size) {
      const auto begin = members.begin() + static_cast<std::ptrdiff_t>(first);
      const auto end =
          members.begin() + static_cast<std::ptrdiff_t>(std::min(members.size(), first + size));
      submit_array(sweep_id, std::vector<JobRecord>(begin, end));
    }
  }
}

fs::path SlurmExecutor::job_dir(const std::string& id) const { return slurm_dir_ / id; }

bool SlurmExecutor::prepare(const JobRecord& job) {
  const fs::path dir = job_dir(job.id);
  try {
    fs::remove_all(dir);
    fs::create_directories(dir);
    write_text(dir / kScenarioName, job.scenario_json);
    const BatchJob batch{job.id, dir, fs::absolute(results_.fresh_partial(job.id)), job.sweep};
    write_text(dir / kScriptName, job_script(options_, batch));
    return true;
  } catch (const std::exception& error) {
    fail_submission(job, error.what());
    return false;
  }
}

void SlurmExecutor::fail_submission(const JobRecord& job, const std::string& why) {
  results_.remove(job.id);
  std::error_code ignored;
  fs::remove_all(job_dir(job.id), ignored);
  const Failure failure{FailureReason::internal, "not submitted to Slurm: " + why};
  store_.mark_failed(job.id, failure);
  log_.job(job.id, "failed", {{"reason", "internal"}, {"detail", failure.detail}});
}

void SlurmExecutor::submit(const JobRecord& job) {
  if (!prepare(job)) return;
  const fs::path dir = job_dir(job.id);
  std::vector<std::string> options{"--job-name=slopesph-" + job.id,
                                   "--output=" + (dir / kOutputName).string(),
                                   "--chdir=" + dir.string()};
  for (std::string& word : common_options(options_)) options.push_back(std::move(word));
  try {
    attach(job, sbatch(options, (dir / kScriptName).string()));
  } catch (const std::exception& error) {
    fail_submission(job, error.what());
  }
}

void SlurmExecutor::submit_array(const std::string& sweep_id,
                                 const std::vector<JobRecord>& members) {
  std::vector<JobRecord> ready;
  std::vector<fs::path> dirs;
  for (const JobRecord& job : members) {
    if (!prepare(job)) continue;
    ready.push_back(job);
    dirs.push_back(job_dir(job.id));
  }
  if (ready.empty()) return;
  // sbatch keeps its own copy of the script: this one goes once it has been submitted.
  const fs::path script = slurm_dir_ / ("array-" + ready.front().id + ".sh");
  std::vector<std::string> options{"--job-name=slopesph-sweep-" + sweep_id,
                                   "--array=0-" + std::to_string(ready.size() - 1),
                                   "--output=/dev/null", "--chdir=" + slurm_dir_.string()};
  for (std::string& word : common_options(options_)) options.push_back(std::move(word));
  std::string array_id;
  try {
    write_text(script, array_script(dirs));
    array_id = sbatch(options, script.string());
  } catch (const std::exception& error) {
    for (const JobRecord& job : ready) fail_submission(job, error.what());
  }
  std::error_code ignored;
  fs::remove(script, ignored);
  if (array_id.empty()) return;
  for (std::size_t task = 0; task < ready.size(); ++task) {
    attach(ready[task], array_id + "_" + std::to_string(task));
  }
}

void SlurmExecutor::attach(const JobRecord& job, const std::string& slurm_id) {
  log_.job(job.id, "submitted", {{"slurm_job_id", slurm_id}, {"attempt", job.attempt}});
  if (store_.attach_slurm_job(job.id, slurm_id)) return;
  // Dismissed while it was being submitted.
  try {
    scancel(slurm_id);
  } catch (const std::exception& error) {
    log_.job(job.id, "slurm error", {{"while", "cancelling"}, {"detail", error.what()}});
  }
  std::lock_guard lock(mutex_);
  cancelling_[job.id] = slurm_id;
}

void SlurmExecutor::follow() {
  const auto followed = store_.slurm_jobs();
  std::map<std::string, std::string> cancelling;
  {
    std::lock_guard lock(mutex_);
    cancelling = cancelling_;
  }
  std::vector<std::string> ids;
  for (const SlurmJob& job : followed) ids.push_back(job.slurm_job_id);
  for (const auto& [id, slurm_id] : cancelling) ids.push_back(slurm_id);
  std::map<std::string, SlurmJobState> states;
  try {
    states = squeue(ids);  // one call for them all
  } catch (const SlurmError& error) {
    log_.service("slurm error", {{"while", "polling squeue"}, {"detail", error.what()}});
    return;
  }
  int running = 0;
  double steps_per_second = 0.0;
  for (const SlurmJob& job : followed) {
    const std::string& id = job.id;
    const std::string& slurm_id = job.slurm_job_id;
    const auto state = states.find(slurm_id);
    if (state != states.end() && !is_finished(state->second.state)) {
      if (!job.started && state->second.state == "PENDING") {
        store_.note_slurm_pending(id, pending_message(slurm_id, state->second.reason));
        continue;
      }
      if (!job.started) note_started(job);
      if (state->second.state == "RUNNING") {
        ++running;
        steps_per_second += record_progress(id);
      }
      continue;
    }
    // Ended between two polls, or cancelled while pending: started first, so that it may end.
    if (!job.started) note_started(job);
    const std::string ended = state == states.end() ? "" : state->second.state;
    // On a shared filesystem the script's exit code may reach this host after Slurm's news of
    // the end: a few polls' grace before a job without one counts as failed.
    if (!fs::exists(job_dir(id) / kExitCodeName) && !ended_by_slurm(ended) &&
        ++awaiting_exit_code_[id] < kExitCodeGracePolls)
      continue;
    awaiting_exit_code_.erase(id);
    settle(id, slurm_id, ended, state == states.end() ? "" : state->second.reason);
  }
  std::map<std::string, std::string> ended;
  for (const auto& [id, slurm_id] : cancelling) {
    const auto state = states.find(slurm_id);
    if (state == states.end() || is_finished(state->second.state)) ended[id] = slurm_id;
  }
  forget_cancelled(ended);
  std::lock_guard lock(mutex_);
  statistics_.running = running;
  statistics_.solver_steps_per_second = steps_per_second;
}

void SlurmExecutor::note_started(const SlurmJob& job) {
  if (store_.mark_slurm_started(job.id, "running in Slurm as job " + job.slurm_job_id))
    log_.job(job.id, "started", {{"slurm_job_id", job.slurm_job_id}});
}

double SlurmExecutor::record_progress(const std::string& id) {
  const std::string text = read_text(job_dir(id) / kProgressName);
  const nlohmann::json progress = nlohmann::json::parse(text, nullptr, false);
  if (!progress.is_object()) return 0.0;  // none yet
  JobProgress record;
  record.stage = progress.value("stage", "");
  record.simulated_time_s = progress.value("simulated_time_s", 0.0);
  record.total_time_s = progress.value("total_time_s", 0.0);
  record.step = progress.value("step", std::int64_t{0});
  if (progress.contains("eta_s") && progress["eta_s"].is_number())
    record.eta_s = progress["eta_s"].get<double>();
  {
    std::lock_guard lock(mutex_);
    auto& last = last_step_[id];
    if (last == record.step && record.step != 0) return 0.0;
    statistics_.solver_steps_total += record.step - last;
    last = record.step;
  }
  store_.record_progress(id, record);
  return progress.value("steps_per_second", 0.0);
}

void SlurmExecutor::settle(const std::string& id, const std::string& slurm_id,
                           const std::string& state, const std::string& reason) {
  const fs::path dir = job_dir(id);
  const FinishedRun run{slurm_id, read_exit_code(dir / kExitCodeName), state, reason,
                        last_error_line(dir / kOutputName)};
  const std::optional<Failure> failure = failure_of(run);
  if (failure) {
    results_.remove(id);
    if (store_.mark_failed(id, *failure)) {
      log_.job(id, "failed",
               {{"reason", reason_name(failure->reason)},
                {"detail", failure->detail},
                {"slurm_job_id", slurm_id},
                {"slurm_state", state}});
    }
  } else {
    publish(id);
  }
  {
    std::lock_guard lock(mutex_);
    last_step_.erase(id);
  }
  std::error_code ignored;
  fs::remove_all(dir, ignored);
}

void SlurmExecutor::publish(const std::string& id) {
  results_.publish(id);
  std::vector<Warning> warnings;
  const nlohmann::json summary =
      nlohmann::json::parse(read_text(results_.file(id, "summary.json")), nullptr, false);
  if (summary.is_object() && summary.contains("warnings")) {
    try {
      warnings = warnings_from_json(summary["warnings"]);
    } catch (const nlohmann::json::exception&) {
    }
  }
  if (!store_.mark_successful(id, finished_message(warnings.size()), warnings)) {
    results_.remove(id);  // dismissed as it ended
    return;
  }
  log_.job(id, "successful", {{"warnings", warnings.size()}});
}

void SlurmExecutor::forget_cancelled(const std::map<std::string, std::string>& ended) {
  for (const auto& [id, slurm_id] : ended) {
    results_.remove(id);
    std::error_code ignored;
    fs::remove_all(job_dir(id), ignored);
    log_.job(id, "stopped", {{"reason", "dismissed"}, {"slurm_job_id", slurm_id}});
  }
  std::lock_guard lock(mutex_);
  for (const auto& [id, slurm_id] : ended) cancelling_.erase(id);
}

std::optional<JobStatus> SlurmExecutor::dismiss(const std::string& id) {
  const auto before = store_.dismiss(id, "dismissed by DELETE /jobs/" + id);
  if (!before) return before;
  const bool unfinished = *before == JobStatus::running || *before == JobStatus::accepted;
  const auto slurm_id = unfinished ? store_.slurm_job_of(id) : std::nullopt;
  if (!slurm_id) {
    // Ended, or queued in the store; or claimed but not yet submitted (no Slurm job yet), and
    // then attach() sees the dismissal.
    if (*before != JobStatus::running) results_.remove(id);
    return before;
  }
  try {  // pending or running in Slurm
    scancel(*slurm_id);
  } catch (const std::exception& error) {
    log_.job(id, "slurm error", {{"while", "cancelling"}, {"detail", error.what()}});
  }
  std::lock_guard lock(mutex_);
  cancelling_[id] = *slurm_id;
  return before;
}

PoolStatistics SlurmExecutor::statistics() const {
  std::lock_guard lock(mutex_);
  return statistics_;
}

}  // namespace slopesph::service
