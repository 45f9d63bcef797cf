// ConnectionStream over a socket pair: what ends a header block, the limits on it, a pipelined
// request kept for the next one, and the deadline on a request's whole body.
#include "server/service/connection_stream.h"

#include <gtest/gtest.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <string>

namespace slopesph::service {
namespace {

using std::chrono::milliseconds;

class ConnectionStreamTest : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_EQ(::socketpair(AF_UNIX, SOCK_STREAM, 0, ends_.data()), 0); }
  void TearDown() override {
    ::close(ends_[0]);
    ::close(ends_[1]);
  }
  void client_sends(const std::string& bytes) {
    ASSERT_EQ(::send(ends_[1], bytes.data(), bytes.size(), 0), static_cast<ssize_t>(bytes.size()));
  }
  int server_end() const { return ends_[0]; }
  static bool never() { return false; }

  std::array<int, 2> ends_{};
};

StreamLimits quick_limits() {
  return {.max_header_bytes = 256,
          .max_line_bytes = 64,
          .body_timeout = milliseconds(150),
          .read_timeout = milliseconds(300),
          .write_timeout = milliseconds(300)};
}

std::string read_bytes(ConnectionStream& stream, std::size_t count) {
  std::string text(count, '\0');
  for (std::size_t got = 0; got < count;) {
    const ssize_t n = stream.read(text.data() + got, count - got);
    if (n <= 0) return text.substr(0, got);
    got += static_cast<std::size_t>(n);
  }
  return text;
}

TEST_F(ConnectionStreamTest, OnlyABlankCrlfLineEndsTheBlock) {
  ConnectionStream stream(server_end(), quick_limits());
  client_sends("GET / HTTP/1.1\r\nHost: x\r\n\r\n");
  EXPECT_EQ(stream.await_header_block(milliseconds(300), never), HeaderWait::complete);
}

TEST_F(ConnectionStreamTest, ABareLineFeedIsMalformed) {
  ConnectionStream stream(server_end(), quick_limits());
  client_sends("GET / HTTP/1.1\r\nHost: x\nA: b\r\n\r\n");
  EXPECT_EQ(stream.await_header_block(milliseconds(300), never), HeaderWait::malformed);
}

TEST_F(ConnectionStreamTest, LimitsOnTheBlockAndOnOneLine) {
  {
    ConnectionStream stream(server_end(), quick_limits());
    client_sends("GET / HTTP/1.1\r\n" + std::string(300, 'a'));  // no end within 256 bytes
    EXPECT_EQ(stream.await_header_block(milliseconds(300), never), HeaderWait::too_large);
  }
  ConnectionStream line(ends_[1], quick_limits());  // the other end: a fresh, empty buffer
  ASSERT_EQ(::send(ends_[0], "GET / HTTP/1.1\r\nA: ", 19, 0), 19);
  const std::string long_value(80, 'b');
  ASSERT_EQ(::send(ends_[0], long_value.data(), long_value.size(), 0), 80);
  ASSERT_EQ(::send(ends_[0], "\r\n\r\n", 4, 0), 4);
  EXPECT_EQ(line.await_header_block(milliseconds(300), never), HeaderWait::too_large);
}

TEST_F(ConnectionStreamTest, AStalledBlockIsTooSlowAndSilenceIsIdle) {
  ConnectionStream stream(server_end(), quick_limits());
  EXPECT_EQ(stream.await_header_block(milliseconds(50), never), HeaderWait::idle);
  client_sends("GET / HTTP/1.1\r\n");
  EXPECT_EQ(stream.await_header_block(milliseconds(50), never), HeaderWait::too_slow);
}

TEST_F(ConnectionStreamTest, APipelinedRequestWaitsInTheBufferForItsTurn) {
  ConnectionStream stream(server_end(), quick_limits());
  const std::string first = "GET /a HTTP/1.1\r\n\r\n", second = "GET /b HTTP/1.1\r\n\r\n";
  client_sends(first + second);
  ASSERT_EQ(stream.await_header_block(milliseconds(300), never), HeaderWait::complete);
  EXPECT_EQ(read_bytes(stream, first.size()), first);
  ASSERT_TRUE(stream.has_unread());
  ASSERT_EQ(stream.await_header_block(milliseconds(300), never), HeaderWait::complete);
  EXPECT_EQ(read_bytes(stream, second.size()), second);
  EXPECT_FALSE(stream.has_unread());
}

TEST_F(ConnectionStreamTest, ABodyThatDoesNotArriveInTimeEndsTheRead) {
  ConnectionStream stream(server_end(), quick_limits());
  client_sends("POST / HTTP/1.1\r\nContent-Length: 10\r\n\r\n12345");
  ASSERT_EQ(stream.await_header_block(milliseconds(300), never), HeaderWait::complete);
  stream.begin_request();
  read_bytes(stream, 39);  // the header block
  EXPECT_EQ(read_bytes(stream, 5), "12345");
  // The read timeout is 300 ms, but the whole body had 150 ms: the read ends at the deadline.
  const auto started = std::chrono::steady_clock::now();
  char byte;
  EXPECT_EQ(stream.read(&byte, 1), -1);
  EXPECT_LT(std::chrono::steady_clock::now() - started, milliseconds(290));
}

}  // namespace
}  // namespace slopesph::service
