// The job store's statements for the Slurm executor: which Slurm job runs which job, and the
// job's status following Slurm's: accepted while Slurm keeps it pending, running once Slurm has
// started it.
#include "server/service/job_store.h"

namespace slopesph::service {

bool JobStore::attach_slurm_job(const std::string& id, const std::string& slurm_job_id) {
  std::lock_guard lock(mutex_);
  auto update = db_.prepare(
      "UPDATE jobs SET slurm_job_id = ?2, status = 'accepted', started = NULL, message = ?3, "
      "updated = ?4 WHERE id = ?1 AND status = 'running'");
  update.bind(1, id).bind(2, slurm_job_id).bind(3, "pending in Slurm as job " + slurm_job_id);
  update.bind(4, rfc3339_now());
  update.run();
  return db_.changes() > 0;
}

std::vector<SlurmJob> JobStore::slurm_jobs() const {
  std::lock_guard lock(mutex_);
  auto query = db_.prepare(
      "SELECT id, slurm_job_id, status = 'running' FROM jobs "
      "WHERE status IN ('accepted', 'running') AND slurm_job_id IS NOT NULL ORDER BY sequence");
  std::vector<SlurmJob> jobs;
  while (query.step()) jobs.push_back({query.text(0), query.text(1), query.integer(2) != 0});
  return jobs;
}

void JobStore::note_slurm_pending(const std::string& id, const std::string& message) {
  std::lock_guard lock(mutex_);
  auto update = db_.prepare(
      "UPDATE jobs SET message = ?2, updated = ?3 WHERE id = ?1 AND status = 'accepted' AND "
      "slurm_job_id IS NOT NULL AND message IS NOT ?2");
  update.bind(1, id).bind(2, message).bind(3, rfc3339_now());
  update.run();
}

bool JobStore::mark_slurm_started(const std::string& id, const std::string& message) {
  std::lock_guard lock(mutex_);
  WriteTransaction transaction(db_);  // with its callbacks
  auto update = db_.prepare(
      "UPDATE jobs SET status = 'running', started = ?3, updated = ?3, message = ?2 "
      "WHERE id = ?1 AND status = 'accepted' AND slurm_job_id IS NOT NULL");
  update.bind(1, id).bind(2, message).bind(3, rfc3339_now());
  update.run();
  const bool changed = db_.changes() > 0;
  if (changed) queue_callbacks(id, CallbackEvent::in_progress);
  transaction.commit();
  return changed;
}

std::vector<std::string> JobStore::running_without_slurm_job() const {
  std::lock_guard lock(mutex_);
  auto query = db_.prepare(
      "SELECT id FROM jobs WHERE status = 'running' AND slurm_job_id IS NULL ORDER BY sequence");
  std::vector<std::string> ids;
  while (query.step()) ids.push_back(query.text(0));
  return ids;
}

std::optional<std::string> JobStore::slurm_job_of(const std::string& id) const {
  std::lock_guard lock(mutex_);
  auto query = db_.prepare("SELECT slurm_job_id FROM jobs WHERE id = ?1");
  query.bind(1, id);
  if (!query.step() || query.is_null(0)) return std::nullopt;
  return query.text(0);
}

}  // namespace slopesph::service
