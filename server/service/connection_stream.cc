#include "server/service/connection_stream.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>

namespace slopesph::service {
namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

// An idle connection looks at give_way() this often.
constexpr milliseconds kIdleSlice{50};
// A refused connection drains what its client still sends for at most this long and this much.
constexpr milliseconds kLingerTime{500};
constexpr std::size_t kLingerBytes = 1 << 20;

bool wait_for(int socket, short events, milliseconds timeout) {
  pollfd entry{socket, events, 0};
  int ready;
  do {
    ready = ::poll(&entry, 1, static_cast<int>(std::max<milliseconds::rep>(0, timeout.count())));
  } while (ready < 0 && errno == EINTR);
  return ready > 0;
}

milliseconds left_until(Clock::time_point deadline) {
  return std::chrono::duration_cast<milliseconds>(deadline - Clock::now());
}

void address_of(const sockaddr_storage& address, std::string& ip, int& port) {
  std::array<char, INET6_ADDRSTRLEN> text{};
  if (address.ss_family == AF_INET) {
    const auto& v4 = reinterpret_cast<const sockaddr_in&>(address);
    ::inet_ntop(AF_INET, &v4.sin_addr, text.data(), text.size());
    port = ntohs(v4.sin_port);
  } else if (address.ss_family == AF_INET6) {
    const auto& v6 = reinterpret_cast<const sockaddr_in6&>(address);
    ::inet_ntop(AF_INET6, &v6.sin6_addr, text.data(), text.size());
    port = ntohs(v6.sin6_port);
  }
  ip = text.data();
}

}  // namespace

ConnectionStream::ConnectionStream(int socket, const StreamLimits& limits)
    : socket_(socket), limits_(limits) {}

std::size_t ConnectionStream::header_block_end() const {
  const std::string_view pending(buffer_.data() + consumed_, buffered());
  const std::size_t blank = pending.find("\r\n\r\n");
  return blank == std::string_view::npos ? blank : blank + 4;
}

HeaderWait ConnectionStream::check_header_block(std::size_t end) const {
  if (end > limits_.max_header_bytes) return HeaderWait::too_large;
  const std::string_view block(buffer_.data() + consumed_, end);
  std::size_t line_start = 0;
  for (std::size_t i = 0; i < block.size(); ++i) {
    if (block[i] != '\n') continue;
    if (i == 0 || block[i - 1] != '\r') return HeaderWait::malformed;
    if (i - line_start > limits_.max_line_bytes) return HeaderWait::too_large;
    line_start = i + 1;
  }
  return HeaderWait::complete;
}

bool ConnectionStream::fill(milliseconds timeout) {
  if (peer_closed_ || !wait_for(socket_, POLLIN, timeout)) return false;
  // Drop what the library has read, so that a pipelining client's buffer does not grow with
  // every request it sends ahead.
  buffer_.erase(0, consumed_);
  consumed_ = 0;
  std::array<char, 16 * 1024> chunk;
  ssize_t received;
  do {
    received = ::recv(socket_, chunk.data(), chunk.size(), 0);
  } while (received < 0 && errno == EINTR);
  if (received <= 0) {
    peer_closed_ = true;
    return false;
  }
  buffer_.append(chunk.data(), static_cast<std::size_t>(received));
  return true;
}

HeaderWait ConnectionStream::await_header_block(milliseconds idle_timeout,
                                                const std::function<bool()>& give_way) {
  const Clock::time_point idle_deadline = Clock::now() + idle_timeout;
  while (buffered() == 0) {
    if (peer_closed_) return HeaderWait::closed;
    if (give_way() || left_until(idle_deadline).count() <= 0) return HeaderWait::idle;
    if (!fill(std::min(kIdleSlice, left_until(idle_deadline))) && peer_closed_) {
      return HeaderWait::closed;
    }
  }
  // The deadline holds for the whole block: a client that sends one header line every few
  // seconds cannot keep the thread for longer.
  const Clock::time_point deadline = Clock::now() + limits_.read_timeout;
  std::size_t end;
  while ((end = header_block_end()) == std::string::npos) {
    if (buffered() > limits_.max_header_bytes) return HeaderWait::too_large;
    if (left_until(deadline).count() <= 0) return HeaderWait::too_slow;
    if (!fill(left_until(deadline)) && peer_closed_) return HeaderWait::closed;
  }
  return check_header_block(end);
}

void ConnectionStream::begin_request() { body_deadline_ = Clock::now() + limits_.body_timeout; }

milliseconds ConnectionStream::read_wait() const {
  return std::max(milliseconds(0), std::min(limits_.read_timeout, left_until(body_deadline_)));
}

bool ConnectionStream::is_readable() const {
  return buffered() > 0 || (!peer_closed_ && wait_for(socket_, POLLIN, read_wait()));
}

bool ConnectionStream::is_writable() const {
  return wait_for(socket_, POLLOUT, limits_.write_timeout);
}

ssize_t ConnectionStream::read(char* data, std::size_t size) {
  if (buffered() == 0 && !fill(read_wait())) return peer_closed_ ? 0 : -1;
  const std::size_t count = std::min(size, buffered());
  std::copy_n(buffer_.data() + consumed_, count, data);
  consumed_ += count;
  return static_cast<ssize_t>(count);
}

ssize_t ConnectionStream::write(const char* data, std::size_t size) {
  if (!is_writable()) return -1;
  ssize_t sent;
  do {
    sent = ::send(socket_, data, size, MSG_NOSIGNAL);
  } while (sent < 0 && errno == EINTR);
  return sent;
}

void ConnectionStream::get_remote_ip_and_port(std::string& ip, int& port) const {
  sockaddr_storage address{};
  socklen_t length = sizeof(address);
  if (::getpeername(socket_, reinterpret_cast<sockaddr*>(&address), &length) == 0) {
    address_of(address, ip, port);
  }
}

void ConnectionStream::get_local_ip_and_port(std::string& ip, int& port) const {
  sockaddr_storage address{};
  socklen_t length = sizeof(address);
  if (::getsockname(socket_, reinterpret_cast<sockaddr*>(&address), &length) == 0) {
    address_of(address, ip, port);
  }
}

void write_refusal(httplib::Stream& stream, int status, const std::string& reason,
                   const std::string& body) {
  std::string response = "HTTP/1.1 " + std::to_string(status) + " " + reason + "\r\n" +
                         "Content-Type: application/problem+json\r\n" +
                         "Content-Length: " + std::to_string(body.size()) + "\r\n" +
                         "Connection: close\r\n\r\n" + body;
  for (std::size_t sent = 0; sent < response.size();) {
    const ssize_t written = stream.write(response.data() + sent, response.size() - sent);
    if (written <= 0) return;
    sent += static_cast<std::size_t>(written);
  }
}

void close_lingering(int socket) {
  ::shutdown(socket, SHUT_WR);
  const Clock::time_point deadline = Clock::now() + kLingerTime;
  std::array<char, 16 * 1024> sink;
  for (std::size_t drained = 0;
       drained < kLingerBytes && wait_for(socket, POLLIN, left_until(deadline));) {
    const ssize_t received = ::recv(socket, sink.data(), sink.size(), 0);
    if (received <= 0) break;
    drained += static_cast<std::size_t>(received);
  }
  ::close(socket);
}

}  // namespace slopesph::service
