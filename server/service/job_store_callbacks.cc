// The job store's callback tables (migration 6 in job_store.cc): subscriptions, kept with their job, and
// deliveries, queued in the transaction of the transition they report.
#include <chrono>

#include "server/service/job_store.h"
#include "server/service/status_document.h"

namespace slopesph::service {
namespace {

double unix_now_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

// The subscription's column that holds the URI of `event`.
const char* uri_column(CallbackEvent event) {
  switch (event) {
    case CallbackEvent::in_progress:
      return "in_progress_uri";
    case CallbackEvent::success:
      return "success_uri";
    case CallbackEvent::failed:
      return "failed_uri";
  }
  return "failed_uri";
}

const char* state_name(CallbackAttempt::Next next) {
  switch (next) {
    case CallbackAttempt::Next::delivered:
      return "delivered";
    case CallbackAttempt::Next::retry:
      return "pending";
    case CallbackAttempt::Next::given_up:
      return "given up";
  }
  return "pending";
}

}  // namespace

const char* event_name(CallbackEvent event) {
  switch (event) {
    case CallbackEvent::in_progress:
      return "inProgress";
    case CallbackEvent::success:
      return "success";
    case CallbackEvent::failed:
      return "failed";
  }
  return "failed";
}

bool JobStore::same_subscription(const std::string& job_id,
                                 const std::optional<Subscriber>& subscriber) const {
  auto query = db_.prepare(
      "SELECT success_uri, failed_uri, in_progress_uri, secret FROM callback_subscriptions "
      "WHERE job_id = ?1");
  query.bind(1, job_id);
  if (!query.step()) return !subscriber;
  if (!subscriber) return false;
  const auto column = [&](int i) {
    return query.is_null(i) ? std::optional<std::string>() : std::optional<std::string>(query.text(i));
  };
  return column(0) == subscriber->success_uri && column(1) == subscriber->failed_uri &&
         column(2) == subscriber->in_progress_uri && query.text(3) == subscriber->secret;
}

void JobStore::insert_subscription(const std::string& job_id, const Subscriber& subscriber) {
  auto insert = db_.prepare(
      "INSERT INTO callback_subscriptions (job_id, success_uri, failed_uri, in_progress_uri, "
      "secret, link_base) VALUES (?1, ?2, ?3, ?4, ?5, ?6)");
  insert.bind(1, job_id).bind(2, subscriber.success_uri).bind(3, subscriber.failed_uri);
  insert.bind(4, subscriber.in_progress_uri).bind(5, subscriber.secret);
  insert.bind(6, subscriber.link_base);
  insert.run();
}

void JobStore::queue_callbacks(const std::string& job_id, CallbackEvent event) {
  auto subscription = db_.prepare(std::string("SELECT ") + uri_column(event) +
                                  ", link_base FROM callback_subscriptions WHERE job_id = ?1");
  subscription.bind(1, job_id);
  if (!subscription.step() || subscription.is_null(0)) return;  // not asked for
  const std::optional<JobRecord> job = read_job(job_id);
  if (!job) return;
  const double now = unix_now_s();
  auto insert = db_.prepare(
      "INSERT INTO callback_deliveries (job_id, event, uri, body, queued_unix_s, "
      "next_attempt_unix_s) VALUES (?1, ?2, ?3, ?4, ?5, ?5)");
  insert.bind(1, job_id).bind(2, std::string(event_name(event))).bind(3, subscription.text(0));
  insert.bind(4, status_document(*job, subscription.text(1)).dump()).bind(5, now);
  insert.run();
}

std::vector<CallbackDelivery> JobStore::due_callbacks(double now_unix_s, int limit) const {
  std::lock_guard lock(mutex_);
  auto query = db_.prepare(
      "SELECT d.id, d.job_id, d.event, d.uri, d.body, s.secret, d.attempts, d.queued_unix_s "
      "FROM callback_deliveries d JOIN callback_subscriptions s ON s.job_id = d.job_id "
      "WHERE d.state = 'pending' AND d.next_attempt_unix_s <= ?1 AND NOT EXISTS ("
      "SELECT 1 FROM callback_deliveries o WHERE o.state = 'pending' AND o.job_id = d.job_id "
      "AND o.uri = d.uri AND o.id < d.id) "
      "ORDER BY d.next_attempt_unix_s LIMIT ?2");
  query.bind(1, now_unix_s).bind(2, std::int64_t{limit});
  std::vector<CallbackDelivery> due;
  while (query.step()) {
    due.push_back({.id = query.integer(0),
                   .job_id = query.text(1),
                   .event = query.text(2),
                   .uri = query.text(3),
                   .body = query.text(4),
                   .secret = query.text(5),
                   .attempts = static_cast<int>(query.integer(6)),
                   .queued_unix_s = query.real(7)});
  }
  return due;
}

void JobStore::record_callback_attempt(std::int64_t delivery_id, const CallbackAttempt& attempt) {
  std::lock_guard lock(mutex_);
  auto update = db_.prepare(
      "UPDATE callback_deliveries SET attempts = attempts + 1, state = ?2, "
      "next_attempt_unix_s = ?3, last_outcome = ?4 WHERE id = ?1 AND state = 'pending'");
  update.bind(1, delivery_id).bind(2, std::string(state_name(attempt.next)));
  update.bind(3, attempt.next_attempt_unix_s).bind(4, attempt.outcome);
  update.run();
}

}  // namespace slopesph::service
