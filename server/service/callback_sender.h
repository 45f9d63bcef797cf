// Delivers callbacks: the status documents the job store queued at each job's transitions,
// POSTed to the subscriber's URIs on threads of its own, so that a slow or dead receiver never
// holds a worker. Each attempt is bounded by short socket timeouts, signed (HMAC-SHA256 of the
// body under the subscription's secret), and logged in the job's log; a failed one is retried
// with exponential back-off until a total time has passed. Deliveries are read from the store,
// so those pending at a crash or a stop go out after the next start (at least once: a receiver
// filters repeats by delivery id).
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <set>
#include <thread>
#include <vector>

#include "server/service/callback.h"
#include "server/service/event_log.h"
#include "server/service/job_store.h"

namespace slopesph::service {

struct CallbackOptions {
  double retry_s = 600.0;           // from queueing to giving up
  double first_backoff_s = 1.0;     // after the first failed attempt, doubling after each
  double longest_backoff_s = 60.0;  // the doubling's cap
  double timeout_s = 5.0;           // connect, and each read and write, of one attempt
  // Attempts at once: one hanging receiver holds one thread for timeout_s, the others go on.
  int threads = 4;
  double poll_interval_s = 0.25;  // how soon a queued delivery is seen (the store is polled)
};

class CallbackSender {
 public:
  CallbackSender(JobStore& store, EventLog& log, CallbackOptions options);
  ~CallbackSender();  // stops
  CallbackSender(const CallbackSender&) = delete;
  CallbackSender& operator=(const CallbackSender&) = delete;

  void start();
  // Joins every thread; an attempt under way ends within its timeouts. What is still pending
  // stays in the store for the next start.
  void stop();

 private:
  void poll_store();  // the one thread that reads due deliveries from the store
  void deliver();     // each delivery thread
  void attempt(const CallbackDelivery& delivery);

  JobStore& store_;
  EventLog& log_;
  CallbackOptions options_;

  std::mutex mutex_;  // guards what follows; never held over a store call or a POST
  std::condition_variable poll_wake_, work_;
  bool stopping_ = false;
  std::deque<CallbackDelivery> ready_;  // due, waiting for a delivery thread
  std::set<std::int64_t> in_flight_;    // in ready_ or being attempted: not taken again
  std::vector<std::thread> threads_;
};

// The attempt's consequence: delivered on a 2xx (`status`; 0 when no answer came), otherwise a
// retry after first_backoff_s * 2^(attempts made before), capped, or given up when that retry
// would start past queued_unix_s + retry_s.
CallbackAttempt next_step(const CallbackDelivery& delivery, int status, double now_unix_s,
                          const CallbackOptions& options);

}  // namespace slopesph::service
