// cpp-httplib's server with our own loop over each connection's requests (connection_stream.h
// says what the library's loop gets wrong): one stream per connection, the header block read
// under a size limit and a deadline (431, 408), an idle keep-alive connection giving its thread
// up when another connection waits for one, and the connection closed for real when a response
// asks for it.
#pragma once

#include <httplib.h>

#include <chrono>
#include <functional>

#include "server/service/connection_stream.h"

namespace slopesph::service {

struct ConnectionHooks {
  std::function<bool()> give_way;           // true: connections are waiting for a thread
  std::function<void(int status)> refused;  // a 431 or 408 the connection answered itself
  std::function<std::string(int status)> refusal_body;  // its problem+json body
};

class GuardedServer : public httplib::Server {
 public:
  GuardedServer(const StreamLimits& limits, ConnectionHooks hooks);

  // Ends the connection that the calling thread serves after its current response: the request's
  // body was not (fully) read, so what follows on the connection is not a request.
  static void close_after_this_response();
  // Gives freed memory back to the system after the current response: glibc keeps it in its
  // arenas, and a few large requests on different threads would leave the process hundreds of MB
  // larger for good.
  static void trim_after_this_response();
  // When the request the calling thread serves began (its header block complete).
  static std::chrono::steady_clock::time_point request_started();

  // After a bind: the library listens with a backlog of 5, so a burst of new connections (200
  // pollers reconnecting) overflows it and each dropped SYN costs its client a 1 s retransmit.
  void widen_backlog();

 private:
  // done: nothing left to read; unread_bytes: a refusal left the client sending (close gently);
  // failed: a request could not be read or answered.
  enum class Ending { done, unread_bytes, failed };

  bool process_and_close_socket(int socket) override;
  // Serves the connection's requests until it closes, idles or is refused.
  Ending serve_requests(ConnectionStream& stream);

  StreamLimits limits_;
  ConnectionHooks hooks_;
};

}  // namespace slopesph::service
