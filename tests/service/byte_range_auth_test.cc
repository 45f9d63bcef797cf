// Single byte ranges (RFC 9110 14.1-14.4) and bearer tokens.
#include <gtest/gtest.h>

#include <fstream>

#include "server/service/auth.h"
#include "server/service/byte_range.h"

namespace slopesph::service {
namespace {

using Kind = ByteRange::Kind;

TEST(ByteRange, NoHeaderMeansTheWholeFile) {
  EXPECT_EQ(parse_byte_range("", 100).kind, Kind::whole);
}

TEST(ByteRange, ClosedRangeIsInclusive) {
  const ByteRange range = parse_byte_range("bytes=10-19", 100);
  ASSERT_EQ(range.kind, Kind::partial);
  EXPECT_EQ(range.first, 10u);
  EXPECT_EQ(range.last, 19u);
  EXPECT_EQ(range.length(), 10u);
}

TEST(ByteRange, OpenAndOverlongRangesEndAtTheLastByte) {
  EXPECT_EQ(parse_byte_range("bytes=90-", 100).last, 99u);
  EXPECT_EQ(parse_byte_range("bytes=90-500", 100).last, 99u);
}

TEST(ByteRange, SuffixRangeTakesTheLastBytes) {
  const ByteRange range = parse_byte_range("bytes=-30", 100);
  ASSERT_EQ(range.kind, Kind::partial);
  EXPECT_EQ(range.first, 70u);
  EXPECT_EQ(range.last, 99u);
  EXPECT_EQ(parse_byte_range("bytes=-500", 100).first, 0u);
}

TEST(ByteRange, StartPastTheEndIsUnsatisfiable) {
  EXPECT_EQ(parse_byte_range("bytes=500-600", 100).kind, Kind::unsatisfiable);
  EXPECT_EQ(parse_byte_range("bytes=100-", 100).kind, Kind::unsatisfiable);
  EXPECT_EQ(parse_byte_range("bytes=-0", 100).kind, Kind::unsatisfiable);
}

TEST(ByteRange, MalformedOrMultipleRangesAreIgnored) {
  EXPECT_EQ(parse_byte_range("bytes=20-10", 100).kind, Kind::whole);
  EXPECT_EQ(parse_byte_range("bytes=a-b", 100).kind, Kind::whole);
  EXPECT_EQ(parse_byte_range("items=1-2", 100).kind, Kind::whole);
  EXPECT_EQ(parse_byte_range("bytes=0-1,5-6", 100).kind, Kind::whole);
  EXPECT_EQ(parse_byte_range("bytes=99999999999999999999-", 100).kind, Kind::whole);
}

std::filesystem::path write_tokens(const std::string& text) {
  const auto path =
      std::filesystem::temp_directory_path() / ("slopesph-tokens-" + std::to_string(::getpid()));
  std::ofstream(path) << text;
  return path;
}

TEST(TokenTable, MapsBearerTokensToOwners) {
  const auto path = write_tokens("# owners\nalice 0123456789abcdef\n\nbob fedcba9876543210\n");
  const TokenTable table = TokenTable::load(path);
  EXPECT_TRUE(table.enabled());
  EXPECT_EQ(table.owner_of("Bearer 0123456789abcdef"), "alice");
  EXPECT_EQ(table.owner_of("Bearer fedcba9876543210"), "bob");
  EXPECT_FALSE(table.owner_of("Bearer wrong-token-wrong-token"));
  EXPECT_FALSE(table.owner_of("0123456789abcdef"));
  EXPECT_FALSE(table.owner_of("Basic 0123456789abcdef"));
  std::filesystem::remove(path);
}

TEST(TokenTable, RejectsShortDuplicateAndMalformedEntries) {
  for (const char* text : {"alice short\n", "alice 0123456789abcdef\nbob 0123456789abcdef\n",
                           "alice\n", "alice 0123456789abcdef extra\n", "# nothing\n"}) {
    const auto path = write_tokens(text);
    EXPECT_THROW(TokenTable::load(path), std::runtime_error) << text;
    std::filesystem::remove(path);
  }
}

TEST(Loopback, OnlyThisMachinesAddressesCount) {
  EXPECT_TRUE(is_loopback_host("127.0.0.1"));
  EXPECT_TRUE(is_loopback_host("127.1.2.3"));
  EXPECT_TRUE(is_loopback_host("::1"));
  EXPECT_TRUE(is_loopback_host("localhost"));
  EXPECT_FALSE(is_loopback_host("0.0.0.0"));
  EXPECT_FALSE(is_loopback_host("::"));
  EXPECT_FALSE(is_loopback_host("192.168.1.10"));
}

}  // namespace
}  // namespace slopesph::service
