// One client connection's byte stream, kept for the connection's whole life. cpp-httplib 0.11.4
// reads each request of a keep-alive connection through a new socket stream, so bytes a client
// sent ahead (a pipelined request) are lost with the old stream's buffer; it waits for a header
// block line by line with no total size and no deadline for the block; and before each write it
// peeks the socket and drops the answer when the client has half-closed (shut down its sending
// side after the request, which HTTP allows). This stream keeps one buffer per connection, reads
// a whole header block under a size limit and a deadline before the library parses it, and
// writes whenever the socket is writable.
#pragma once

#include <httplib.h>

#include <chrono>
#include <cstddef>
#include <functional>
#include <string>

namespace slopesph::service {

struct StreamLimits {
  std::size_t max_header_bytes = 32 * 1024;  // request line and headers, as nginx's default
  std::size_t max_line_bytes = 8 * 1024;     // one line (the library's own limit), as 431
  // The whole body of one request (8 MiB at 70 KB/s): a client that sends a byte just within
  // each read timeout cannot hold a thread for longer.
  std::chrono::milliseconds body_timeout{120'000};
  std::chrono::milliseconds read_timeout{10'000};   // one read of a body; a whole header block
  std::chrono::milliseconds write_timeout{10'000};  // one write
};

// What waiting for the next request's header block came to.
enum class HeaderWait {
  complete,   // a whole header block is buffered
  idle,       // no byte of a next request within the keep-alive timeout, or asked to give way
  closed,     // the client closed or the socket failed
  too_large,  // more than max_header_bytes before the blank line: answer 431
  too_slow,   // the block started but did not end within read_timeout: answer 408
  malformed,  // a line ends in a bare LF: answer 400 (a proxy could read the block otherwise)
};

class ConnectionStream : public httplib::Stream {
 public:
  ConnectionStream(int socket, const StreamLimits& limits);

  // Waits up to `idle_timeout` for the first byte of the next request (polled in short slices;
  // `give_way()` true ends the wait early so that an idle connection frees its thread for a
  // waiting one), then up to read_timeout for the rest of its header block.
  HeaderWait await_header_block(std::chrono::milliseconds idle_timeout,
                                const std::function<bool()>& give_way);

  // The request whose header block was just read begins: its body's deadline starts.
  void begin_request();
  // Bytes received and not read: a pipelined request, or a body nobody read.
  bool has_unread() const { return buffered() > 0; }

  bool is_readable() const override;
  bool is_writable() const override;
  ssize_t read(char* data, std::size_t size) override;
  ssize_t write(const char* data, std::size_t size) override;
  void get_remote_ip_and_port(std::string& ip, int& port) const override;
  void get_local_ip_and_port(std::string& ip, int& port) const override;
  int socket() const override { return socket_; }

 private:
  std::size_t buffered() const { return buffer_.size() - consumed_; }
  // Where the pending header block ends (after its blank line), or npos.
  std::size_t header_block_end() const;
  HeaderWait check_header_block(std::size_t end) const;
  // Appends what the socket has (waiting up to `timeout`); false on timeout, close or error.
  bool fill(std::chrono::milliseconds timeout);

  int socket_;
  StreamLimits limits_;
  std::string buffer_;        // received, not all read by the library yet
  std::size_t consumed_ = 0;  // bytes of buffer_ already read
  bool peer_closed_ = false;
  std::chrono::steady_clock::time_point body_deadline_ =
      std::chrono::steady_clock::time_point::max();
  // The read timeout, cut short by the body's deadline.
  std::chrono::milliseconds read_wait() const;
};

// Writes a complete response with a problem+json body and Connection: close, for the answers the
// connection gives before the library sees the request (431, 408).
void write_refusal(httplib::Stream& stream, int status, const std::string& reason,
                   const std::string& body);

// Ends a connection that may still carry unread bytes: stops sending, reads and drops what the
// client still sends for a short while (so that the answer is not lost to a reset), closes.
void close_lingering(int socket);

}  // namespace slopesph::service
