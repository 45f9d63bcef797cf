#include "server/service/callback_sender.h"

#include "server/service/hmac.h"
#include "server/service/subscriber.h"

#include <httplib.h>  // after every header that may bring in Eigen

#include <algorithm>
#include <chrono>
#include <cmath>

namespace slopesph::service {
namespace {

constexpr int kBatch = 64;  // due deliveries read per poll

using Clock = std::chrono::steady_clock;

double unix_now_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

struct PostResult {
  int status = 0;     // the HTTP status; 0 when no answer came
  std::string error;  // why not, then
};

PostResult post_once(const CallbackDelivery& delivery, double timeout_s) {
  const std::optional<HttpUri> uri = split_http_uri(delivery.uri);
  if (!uri) return {0, "not an http:// URI"};  // validated at submission: an edited store
  httplib::Client client(uri->host, uri->port);
  const auto timeout = std::chrono::microseconds(std::llround(timeout_s * 1e6));
  client.set_connection_timeout(timeout);
  client.set_read_timeout(timeout);
  client.set_write_timeout(timeout);
  const httplib::Headers headers = {
      {"X-SlopeSPH-Signature", "sha256=" + hmac_sha256_hex(delivery.secret, delivery.body)},
      {"X-SlopeSPH-Event", delivery.event},
      {"X-SlopeSPH-Delivery", std::to_string(delivery.id)},
      {"X-SlopeSPH-Job", delivery.job_id},
      {"User-Agent", "slopesph-callbacks"}};
  const httplib::Result result =
      client.Post(uri->target, headers, delivery.body, "application/json");
  if (!result) return {0, httplib::to_string(result.error())};
  return {result->status, ""};
}

// One attempt, whatever the library throws (a port it cannot read, memory): an error outcome
// for the delivery, never an exception out of the sender's thread, which would end the process.
PostResult post(const CallbackDelivery& delivery, double timeout_s) {
  try {
    return post_once(delivery, timeout_s);
  } catch (const std::exception& error) {
    return {0, std::string("the request could not be made: ") + error.what()};
  }
}

double round_to_ms(double seconds) { return std::round(seconds * 1000.0) / 1000.0; }

// The job log's line for one attempt: what was sent where, what came of it, what happens next.
nlohmann::ordered_json attempt_fields(const CallbackDelivery& delivery, const PostResult& result,
                                      double duration_s, const CallbackAttempt& step,
                                      double now_unix_s) {
  nlohmann::ordered_json fields = {{"delivery", delivery.id},
                                   {"callback", delivery.event},
                                   {"uri", delivery.uri},
                                   {"attempt", delivery.attempts + 1}};
  if (result.status > 0) {
    fields["http_status"] = result.status;
  } else {
    fields["error"] = result.error;
  }
  fields["duration_ms"] = std::lround(duration_s * 1000.0);
  switch (step.next) {
    case CallbackAttempt::Next::delivered:
      fields["outcome"] = "delivered";
      break;
    case CallbackAttempt::Next::retry:
      fields["outcome"] = "retrying";
      fields["retry_in_s"] = round_to_ms(step.next_attempt_unix_s - now_unix_s);
      break;
    case CallbackAttempt::Next::given_up:
      fields["outcome"] = "given up";
      fields["pending_s"] = round_to_ms(now_unix_s - delivery.queued_unix_s);
      break;
  }
  return fields;
}

}  // namespace

CallbackAttempt next_step(const CallbackDelivery& delivery, int status, double now_unix_s,
                          const CallbackOptions& options) {
  if (status >= 200 && status < 300) return {CallbackAttempt::Next::delivered, 0.0, ""};
  const double backoff_s =
      std::min(options.first_backoff_s * std::exp2(delivery.attempts), options.longest_backoff_s);
  const double next_s = now_unix_s + backoff_s;
  if (next_s > delivery.queued_unix_s + options.retry_s) {
    return {CallbackAttempt::Next::given_up, 0.0, ""};
  }
  return {CallbackAttempt::Next::retry, next_s, ""};
}

CallbackSender::CallbackSender(JobStore& store, EventLog& log, CallbackOptions options)
    : store_(store), log_(log), options_(options) {}

CallbackSender::~CallbackSender() { stop(); }

void CallbackSender::start() {
  std::lock_guard lock(mutex_);
  threads_.emplace_back([this] { poll_store(); });
  for (int i = 0; i < options_.threads; ++i) threads_.emplace_back([this] { deliver(); });
}

void CallbackSender::stop() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  poll_wake_.notify_all();
  work_.notify_all();
  for (auto& thread : threads_) thread.join();
  threads_.clear();
}

void CallbackSender::poll_store() {
  std::unique_lock lock(mutex_);
  while (!stopping_) {
    lock.unlock();
    std::vector<CallbackDelivery> due;
    try {
      due = store_.due_callbacks(unix_now_s(), kBatch);
    } catch (const std::exception& error) {  // busy or worse: the next poll tries again
      log_.service("store error", {{"while", "reading due callbacks"}, {"detail", error.what()}});
    }
    lock.lock();
    for (CallbackDelivery& delivery : due) {
      if (in_flight_.insert(delivery.id).second) ready_.push_back(std::move(delivery));
    }
    work_.notify_all();
    poll_wake_.wait_for(lock, std::chrono::duration<double>(options_.poll_interval_s),
                        [this] { return stopping_; });
  }
}

void CallbackSender::deliver() {
  std::unique_lock lock(mutex_);
  for (;;) {
    work_.wait(lock, [this] { return stopping_ || !ready_.empty(); });
    if (stopping_) return;
    const CallbackDelivery delivery = std::move(ready_.front());
    ready_.pop_front();
    lock.unlock();
    attempt(delivery);
    lock.lock();
    in_flight_.erase(delivery.id);
  }
}

void CallbackSender::attempt(const CallbackDelivery& delivery) {
  const auto started = Clock::now();
  const PostResult result = post(delivery, options_.timeout_s);
  const double duration_s = std::chrono::duration<double>(Clock::now() - started).count();
  const double now = unix_now_s();
  CallbackAttempt step = next_step(delivery, result.status, now, options_);
  step.outcome = result.status > 0 ? "HTTP " + std::to_string(result.status) : result.error;
  log_.job(delivery.job_id, "callback", attempt_fields(delivery, result, duration_s, step, now));
  try {
    store_.record_callback_attempt(delivery.id, step);
  } catch (const std::exception& error) {  // still pending: attempted again (at least once)
    log_.job(delivery.job_id, "store error",
             {{"while", "recording a callback attempt"}, {"detail", error.what()}});
  }
}

}  // namespace slopesph::service
