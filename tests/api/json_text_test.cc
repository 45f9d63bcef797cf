// JSON text from outside: every way it can be wrong is one sentence, in valid UTF-8.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "api/json_text.h"
#include "api/scenario_json.h"

namespace slopesph::api {
namespace {

// Strict UTF-8 check independent of valid_utf8: nlohmann's serialiser refuses ill-formed bytes
// in a string (type_error.316) unless told to replace them.
bool is_valid_utf8(const std::string& text) {
  try {
    static_cast<void>(nlohmann::json(text).dump());
    return true;
  } catch (const nlohmann::json::type_error&) {
    return false;
  }
}

TEST(JsonText, ParsesADocument) {
  const ParsedText parsed = parse_json_text(R"({"a": [1, 2.5, "x"]})");
  ASSERT_TRUE(parsed.document);
  EXPECT_EQ(parsed.document->at("a").at(1).get<double>(), 2.5);
  EXPECT_EQ(parsed.error, "");
}

TEST(JsonText, NumbersBeyondADoubleAreAnErrorNotAnException) {
  const std::vector<std::string> texts = {R"({"h": 1e999})", R"({"h": -1e999})",
                                          "{\"h\": " + std::string(400, '9') + "}"};
  for (const std::string& text : texts) {
    const ParsedText parsed = parse_json_text(text);
    EXPECT_FALSE(parsed.document) << text;
    EXPECT_NE(parsed.error.find("overflow"), std::string::npos) << parsed.error;
  }
}

std::string nested(int depth, const std::string& inside = "") {
  return std::string(static_cast<std::size_t>(depth), '[') + inside +
         std::string(static_cast<std::size_t>(depth), ']');
}

TEST(JsonText, NestingUpToTheLimitParses) {
  const ParsedText parsed = parse_json_text("{\"a\": " + nested(kMaxJsonDepth - 1, "1") + "}");
  ASSERT_TRUE(parsed.document) << parsed.error;
}

TEST(JsonText, DeeperNestingIsAnErrorWhereItPassesTheLimit) {
  // 70,000 levels once overflowed the stack when the document was walked (copied level by level).
  for (const int depth : {kMaxJsonDepth + 1, 70000}) {
    const ParsedText parsed = parse_json_text("{\"a\":\n " + nested(depth - 1) + "}");
    EXPECT_FALSE(parsed.document) << depth;
    // The brace on line 1 opens level 1; line 2 is a space and then the brackets, so the
    // bracket in column c opens level c, and the first one refused is in column limit + 1.
    EXPECT_EQ(parsed.error.rfind("nesting error at line 2, column " +
                                     std::to_string(kMaxJsonDepth + 1) + ":", 0), 0u)
        << parsed.error;
  }
}

TEST(JsonText, BracketsInsideStringsAreNotNesting) {
  const std::string brackets(200, '[');
  const ParsedText parsed = parse_json_text("{\"a\": \"" + brackets + "\\\"{\"}");
  ASSERT_TRUE(parsed.document) << parsed.error;
  EXPECT_EQ(parsed.document->at("a").get<std::string>(), brackets + "\"{");
}

TEST(JsonText, AKeyRepeatedInAnObjectIsAnErrorWithItsPointer) {
  // The parser would keep the last value and drop the first without a word.
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"({"a": 1, "a": 2})", "/a"},
      {R"({"ground_motion": {"amplitude_gal": 600, "type": "sine", "amplitude_gal": 60}})",
       "/ground_motion/amplitude_gal"},
      {R"({"materials": [{"name": "x"}, {"name": "y", "e/f~": 1, "e/f~": 2}]})",
       "/materials/1/e~1f~0"},
      {R"({"m": [[1, {"k": 0}], [2, {"k": 1, "k": 2}]]})", "/m/1/1/k"}};
  for (const auto& [text, pointer] : cases) {
    const ParsedText parsed = parse_json_text(text);
    EXPECT_FALSE(parsed.document) << text;
    EXPECT_EQ(parsed.error,
              "repeated key at " + pointer + ": each key may appear once in an object")
        << text;
  }
}

TEST(JsonText, TheSameKeyInDifferentObjectsIsNotRepeated) {
  const ParsedText parsed =
      parse_json_text(R"({"a": {"k": 1}, "b": {"k": 2}, "c": [{"k": 3}, {"k": 4}], "k": 5})");
  ASSERT_TRUE(parsed.document) << parsed.error;
  EXPECT_EQ(parsed.document->at("c").at(1).at("k").get<int>(), 4);
}

TEST(JsonText, IllFormedUtf8IsAnErrorInValidUtf8) {
  const std::vector<std::string> texts = {"{\"n\": \"\xff\"}", "{\"n\": \"\xc0\xaf\"}",
                                          "{\"n\": \"\xed\xa0\x80\"}", "\xfe\xff{}"};
  for (const std::string& text : texts) {
    const ParsedText parsed = parse_json_text(text);
    EXPECT_FALSE(parsed.document);
    EXPECT_FALSE(parsed.error.empty());
    EXPECT_TRUE(is_valid_utf8(parsed.error)) << parsed.error;
  }
}

TEST(JsonText, ValidUtf8ReplacesEachBadByteAndKeepsGoodSequences) {
  EXPECT_EQ(valid_utf8("a\xff" "b"), "a\xEF\xBF\xBD" "b");
  EXPECT_EQ(valid_utf8("\xc0\xaf"), "\xEF\xBF\xBD\xEF\xBF\xBD");  // overlong: two bad bytes
  EXPECT_EQ(valid_utf8("\xe2\x82\xac \xf0\x9f\x98\x80"), "\xe2\x82\xac \xf0\x9f\x98\x80");
  EXPECT_EQ(valid_utf8("\xe2\x82"), "\xEF\xBF\xBD\xEF\xBF\xBD");  // truncated at the end
}

TEST(JsonText, PrefixCutsBeforeACodePoint) {
  const std::string euros = "\xe2\x82\xac\xe2\x82\xac\xe2\x82\xac";  // three 3-byte characters
  EXPECT_EQ(utf8_prefix(euros, 4), "\xe2\x82\xac");
  EXPECT_EQ(utf8_prefix(euros, 6), "\xe2\x82\xac\xe2\x82\xac");
  EXPECT_EQ(utf8_prefix("abc", 10), "abc");
}

// The field errors quote what they got, shortened: a long non-ASCII string must be cut between
// characters, or the error list would not serialise.
TEST(JsonText, FieldErrorsQuoteLongNonAsciiValuesInValidUtf8) {
  // One ASCII byte, then two-byte characters: a cut after 37 bytes of the quoted value ("x and
  // 35 bytes) falls inside one.
  std::string long_name = "x";
  for (int i = 0; i < 40; ++i) long_name += "\xc3\xa9";  // e acute
  const nlohmann::json document = {{"geometry", {{"height_m", long_name}}}};
  const ParsedScenario parsed = parse_scenario(document);
  ASSERT_FALSE(parsed.errors.empty());
  for (const FieldError& error : parsed.errors) {
    EXPECT_TRUE(is_valid_utf8(error.message)) << error.message;
  }
  EXPECT_NO_THROW(errors_to_json(parsed.errors).dump());
}

// A record of a million bad values must not become a million errors: the first 100 are listed
// and one last entry counts the rest.
TEST(JsonText, ErrorListIsCappedWithACountOfTheRest) {
  nlohmann::json values = nlohmann::json::array();
  for (int i = 0; i < 1000; ++i) values.push_back("x");
  const nlohmann::json document = {
      {"ground_motion",
       {{"type", "record"}, {"time_step_s", 0.01}, {"acceleration_gal", values}}}};
  const ParsedScenario parsed = parse_scenario(document);
  ASSERT_EQ(parsed.errors.size(), 101u);
  EXPECT_EQ(parsed.errors[0].pointer, "/ground_motion/acceleration_gal/0");
  EXPECT_EQ(parsed.errors[99].pointer, "/ground_motion/acceleration_gal/99");
  EXPECT_EQ(parsed.errors[100].pointer, "");
  EXPECT_NE(parsed.errors[100].message.find("and 900 more problems"), std::string::npos)
      << parsed.errors[100].message;
}

}  // namespace
}  // namespace slopesph::api
