#include "server/service/guarded_server.h"

#include <malloc.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <utility>

namespace slopesph::service {
namespace {

thread_local bool close_requested = false;
thread_local bool trim_requested = false;
thread_local std::chrono::steady_clock::time_point started;

// Request ranges are read by the download routes themselves (byte_range.h): left in the parsed
// request, the library would apply them a second time to every response, error bodies included,
// with a bogus Content-Range. The Range header itself stays for the routes to read.
void forget_ranges(httplib::Request& request) { request.ranges.clear(); }

}  // namespace

GuardedServer::GuardedServer(const StreamLimits& limits, ConnectionHooks hooks)
    : limits_(limits), hooks_(std::move(hooks)) {}

void GuardedServer::close_after_this_response() { close_requested = true; }

void GuardedServer::trim_after_this_response() { trim_requested = true; }

std::chrono::steady_clock::time_point GuardedServer::request_started() { return started; }

GuardedServer::Ending GuardedServer::serve_requests(ConnectionStream& stream) {
  const std::chrono::milliseconds idle_timeout(keep_alive_timeout_sec_ * 1000);
  for (std::size_t served = 0; served < keep_alive_max_count_; ++served) {
    if (svr_sock_ == INVALID_SOCKET) return Ending::done;  // the server is stopping
    // Only a connection that has been answered gives way: a new one waits for its first request.
    const std::function<bool()> never = [] { return false; };
    switch (stream.await_header_block(idle_timeout, served == 0 ? never : hooks_.give_way)) {
      case HeaderWait::complete:
        break;
      case HeaderWait::too_large:
        hooks_.refused(431);
        write_refusal(stream, 431, "Request Header Fields Too Large", hooks_.refusal_body(431));
        return Ending::unread_bytes;
      case HeaderWait::malformed:
        hooks_.refused(400);
        write_refusal(stream, 400, "Bad Request", hooks_.refusal_body(400));
        return Ending::unread_bytes;
      case HeaderWait::too_slow:
        hooks_.refused(408);
        write_refusal(stream, 408, "Request Timeout", hooks_.refusal_body(408));
        return Ending::unread_bytes;
      case HeaderWait::idle:
      case HeaderWait::closed:
        return Ending::done;
    }
    stream.begin_request();
    close_requested = false;
    started = std::chrono::steady_clock::now();
    bool connection_closed = false;
    const bool last = served + 1 == keep_alive_max_count_;
    const bool answered = process_request(stream, last, connection_closed, forget_ranges);
    // The request and its response are gone now (locals of process_request).
    if (std::exchange(trim_requested, false)) malloc_trim(0);
    if (!answered) return Ending::failed;
    if (close_requested) return Ending::unread_bytes;
    if (connection_closed) return Ending::done;
  }
  return Ending::done;
}

void GuardedServer::widen_backlog() {
  if (svr_sock_ != INVALID_SOCKET) ::listen(svr_sock_, SOMAXCONN);  // Linux: resizes the queue
}

bool GuardedServer::process_and_close_socket(int socket) {
  ConnectionStream stream(socket, limits_);
  Ending ending = Ending::failed;
  try {
    ending = serve_requests(stream);
  } catch (...) {  // a hook outside the library's own handlers threw: still close the socket
  }
  if (ending == Ending::unread_bytes || stream.has_unread()) {  // an answer a reset would lose
    close_lingering(socket);
  } else {
    ::shutdown(socket, SHUT_RDWR);
    ::close(socket);
  }
  return ending != Ending::failed;
}

}  // namespace slopesph::service
