// The job store's sweeps (migration 5 in job_store.cc): a sweep and all its members inserted in
// one transaction, its Idempotency-Key, and the reads of GET /sweeps.
#include <limits>

#include <nlohmann/json.hpp>

#include "server/service/job_store.h"
#include "server/service/job_store_rows.h"

namespace slopesph::service {
namespace {

using store_rows::kColumns;
using store_rows::read_record;

const char* const kSweepColumns =
    "sequence, id, owner, name, tags, combine, varied, member_count, created";

SweepRecord read_sweep(const Statement& row) {
  SweepRecord sweep;
  sweep.sequence = row.integer(0);
  sweep.id = row.text(1);
  sweep.owner = row.text(2);
  sweep.name = row.text(3);
  // Written by the store from valid JSON; an edited row shows empty rather than failing.
  const nlohmann::json tags = nlohmann::json::parse(row.text(4), nullptr, false);
  if (tags.is_object()) {
    for (const auto& [key, value] : tags.items()) {
      if (value.is_string()) sweep.tags[key] = value.get<std::string>();
    }
  }
  sweep.combine = row.text(5);
  sweep.varied = nlohmann::json::parse(row.text(6), nullptr, false);
  if (sweep.varied.is_discarded()) sweep.varied = nlohmann::json::array();
  sweep.member_count = row.integer(7);
  sweep.created = row.text(8);
  return sweep;
}

}  // namespace

std::optional<SweepRecord> JobStore::sweep_for_key(const std::string& owner,
                                                   const std::string& key,
                                                   std::string& request_json) {
  auto earlier = db_.prepare(
      "SELECT s.sequence, s.id, s.owner, s.name, s.tags, s.combine, s.varied, s.member_count, "
      "s.created, s.request FROM sweep_idempotency_keys k JOIN sweeps s ON s.id = k.sweep_id "
      "WHERE k.owner = ?1 AND k.key = ?2 AND "
      "k.created > strftime('%Y-%m-%dT%H:%M:%fZ', 'now', '-1 day')");
  earlier.bind(1, owner).bind(2, key);
  if (earlier.step()) {
    request_json = earlier.text(9);
    return read_sweep(earlier);
  }
  auto expired = db_.prepare("DELETE FROM sweep_idempotency_keys WHERE owner = ?1 AND key = ?2");
  expired.bind(1, owner).bind(2, key);
  expired.run();
  return std::nullopt;
}

SweepSubmission JobStore::insert_sweep(const NewSweep& sweep, const std::vector<NewJob>& members,
                                       const std::optional<std::string>& key, int max_queued) {
  std::lock_guard lock(mutex_);
  WriteTransaction transaction(db_);
  if (key) {
    std::string earlier_request;
    if (std::optional<SweepRecord> earlier = sweep_for_key(sweep.owner, *key, earlier_request)) {
      const bool same = earlier_request == sweep.request_json;
      return {same ? Submission::Outcome::replayed : Submission::Outcome::key_reused,
              std::move(earlier)};
    }
  }
  const std::int64_t waiting = waiting_jobs();
  if (waiting + static_cast<std::int64_t>(members.size()) > max_queued) {
    return {Submission::Outcome::queue_full, std::nullopt, waiting};
  }
  auto insert = db_.prepare(
      std::string("INSERT INTO sweeps (id, owner, name, tags, combine, varied, request, "
                  "member_count, created) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9) RETURNING ") +
      kSweepColumns);
  insert.bind(1, sweep.id).bind(2, sweep.owner).bind(3, sweep.name);
  insert.bind(4, nlohmann::json(sweep.tags).dump()).bind(5, sweep.combine);
  insert.bind(6, sweep.varied.dump()).bind(7, sweep.request_json);
  insert.bind(8, static_cast<std::int64_t>(members.size())).bind(9, rfc3339_now());
  insert.step();
  SweepRecord record = read_sweep(insert);
  insert.run();
  // The room for every member was checked above, once.
  for (const NewJob& member : members) {
    insert_in(transaction, member, std::numeric_limits<int>::max());
  }
  if (key) {
    auto remember = db_.prepare(
        "INSERT INTO sweep_idempotency_keys (owner, key, sweep_id, created) VALUES (?1, ?2, ?3, ?4)");
    remember.bind(1, sweep.owner).bind(2, *key).bind(3, record.id).bind(4, record.created);
    remember.run();
  }
  transaction.commit();
  return {Submission::Outcome::created, std::move(record)};
}

std::optional<SweepRecord> JobStore::find_sweep(const std::string& id,
                                                const std::optional<std::string>& owner) const {
  std::lock_guard lock(mutex_);
  auto query = db_.prepare(std::string("SELECT ") + kSweepColumns +
                           " FROM sweeps WHERE id = ?1 AND (?2 IS NULL OR owner = ?2)");
  query.bind(1, id).bind(2, owner);
  if (!query.step()) return std::nullopt;
  return read_sweep(query);
}

std::vector<JobRecord> JobStore::sweep_members(const std::string& id) const {
  static const std::string sql = [] {
    std::string columns = kColumns;
    columns.replace(columns.find("scenario"), std::string("scenario").size(), "'' AS scenario");
    return "SELECT " + columns + " FROM jobs WHERE sweep_id = ?1 ORDER BY sweep_index";
  }();
  std::lock_guard lock(mutex_);
  auto query = db_.prepare(sql);
  query.bind(1, id);
  std::vector<JobRecord> members;
  while (query.step()) members.push_back(read_record(query));
  return members;
}

SweepPage JobStore::list_sweeps(const std::optional<std::string>& owner, int limit) const {
  std::lock_guard lock(mutex_);
  auto query = db_.prepare(std::string("SELECT ") + kSweepColumns +
                           " FROM sweeps WHERE ?1 IS NULL OR owner = ?1 ORDER BY sequence DESC "
                           "LIMIT ?2");
  query.bind(1, owner).bind(2, std::int64_t{limit});
  SweepPage page;
  while (query.step()) page.sweeps.push_back(read_sweep(query));
  auto count = db_.prepare("SELECT count(*) FROM sweeps WHERE ?1 IS NULL OR owner = ?1");
  count.bind(1, owner);
  count.step();
  page.matched = count.integer(0);
  return page;
}

}  // namespace slopesph::service
