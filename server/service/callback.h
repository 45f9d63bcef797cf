// Callbacks (OGC API - Processes `subscriber`): what a submission asks for, and one delivery of a
// job's status document to one of its URIs, as the job store keeps them.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace slopesph::service {

// The execute request's `subscriber`, validated (subscriber.h). The URIs are absolute http://.
struct Subscriber {
  std::optional<std::string> success_uri, failed_uri, in_progress_uri;
  std::string secret;     // the HMAC-SHA256 key of the signature header; never shown or logged
  std::string link_base;  // the submission's link_base (http_routes.h), for the bodies' links
};

// inProgress when a run starts, success when the job is successful, failed when it fails or is
// dismissed before it finished.
enum class CallbackEvent { in_progress, success, failed };
const char* event_name(CallbackEvent event);  // inProgress, success, failed

// A pending delivery, as the sender reads it from the store.
struct CallbackDelivery {
  std::int64_t id = 0;  // unique in this store: the receiver's duplicate filter
  std::string job_id;
  std::string event;  // event_name()
  std::string uri;
  std::string body;    // the status document when the event happened, sent byte for byte
  std::string secret;  // the subscription's
  int attempts = 0;    // made so far
  double queued_unix_s = 0.0;
};

// What one attempt came to, for the store.
struct CallbackAttempt {
  enum class Next { delivered, retry, given_up };
  Next next = Next::retry;
  double next_attempt_unix_s = 0.0;  // with retry
  std::string outcome;               // "HTTP 500", "connection refused", ...: the last one kept
};

}  // namespace slopesph::service
