// Callbacks without a network: the signature's HMAC against RFC 4231, the subscriber block's
// checks, the retry schedule, and the deliveries the job store queues at each transition.
#include <gtest/gtest.h>

#include <algorithm>

#include "server/service/callback_sender.h"
#include "server/service/hmac.h"
#include "server/service/http_routes.h"
#include "server/service/job_store.h"
#include "server/service/subscriber.h"
#include "tests/service/service_test_support.h"

namespace slopesph::service {
namespace {

// RFC 4231 section 4.2 (test case 1) and 4.3 (test case 2), HMAC-SHA-256.
TEST(Hmac, MatchesRfc4231TestCases) {
  EXPECT_EQ(hmac_sha256_hex(std::string(20, '\x0b'), "Hi There"),
            "b0344c61d8db38535ca8afceaf0bf12b881dc200c9833da726e9376c2e32cff7");
  EXPECT_EQ(hmac_sha256_hex("Jefe", "what do ya want for nothing?"),
            "5bdcc146bf60754e6a042426089575c75a003f089d2739839dec58b964ec3843");
}

// RFC 4231 section 4.7 (test case 6): a key longer than SHA-256's 64-byte block is hashed first.
TEST(Hmac, HashesAKeyLongerThanTheBlock) {
  EXPECT_EQ(hmac_sha256_hex(std::string(131, '\xaa'),
                            "Test Using Larger Than Block-Size Key - Hash Key First"),
            "60e431591ee0b67f0d8a26aacbf5b77f8e0bc6213728c5140546040f0ee37f54");
}

const char* const kSecret = "0123456789abcdef";

std::vector<std::string> pointers(const ParsedSubscriber& parsed) {
  std::vector<std::string> found;
  for (const auto& error : parsed.errors) found.push_back(error.pointer);
  return found;
}

TEST(Subscriber, AcceptsHttpUrisAndASecret) {
  const auto parsed = parse_subscriber({{"successUri", "http://127.0.0.1:9/done?job=1"},
                                        {"inProgressUri", "http://receiver.example/cb"},
                                        {"secret", kSecret}});
  ASSERT_TRUE(parsed.subscriber) << parsed.errors.front().message;
  EXPECT_EQ(parsed.subscriber->success_uri, "http://127.0.0.1:9/done?job=1");
  EXPECT_EQ(parsed.subscriber->in_progress_uri, "http://receiver.example/cb");
  EXPECT_FALSE(parsed.subscriber->failed_uri);
  EXPECT_EQ(parsed.subscriber->secret, kSecret);
}

TEST(Subscriber, ReportsEachProblemAtItsPointer) {
  const auto parsed = parse_subscriber({{"successUri", "https://receiver.example/cb"},
                                        {"failedUri", "/relative"},
                                        {"inProgressUri", 7},
                                        {"colour", "red"},
                                        {"a/b", 1}});
  const std::vector<std::string> expected = {"/subscriber/a~1b",          "/subscriber/colour",
                                             "/subscriber/successUri",    "/subscriber/failedUri",
                                             "/subscriber/inProgressUri", "/subscriber/secret"};
  EXPECT_EQ(pointers(parsed), expected);
  EXPECT_FALSE(parsed.subscriber);
  EXPECT_NE(parsed.errors[2].message.find("https is not supported"), std::string::npos);
}

TEST(Subscriber, NeedsAUriAndASecretOfBoundedLength) {
  EXPECT_EQ(pointers(parse_subscriber({{"secret", kSecret}})),
            std::vector<std::string>{"/subscriber"});
  EXPECT_EQ(pointers(parse_subscriber("http://x/")), std::vector<std::string>{"/subscriber"});
  const nlohmann::json uri = "http://x/";
  for (const std::string& secret :
       {std::string(15, 's'), std::string(257, 's'), std::string("with blanks in it!")}) {
    const auto parsed = parse_subscriber({{"successUri", uri}, {"secret", secret}});
    EXPECT_EQ(pointers(parsed), std::vector<std::string>{"/subscriber/secret"}) << secret;
    EXPECT_EQ(parsed.errors.front().message.find(secret), std::string::npos)
        << "the message must not repeat the secret";
  }
  EXPECT_TRUE(
      parse_subscriber({{"successUri", uri}, {"secret", std::string(256, 's')}}).subscriber);
}

// The OpenAPI document states the checks parse_subscriber makes: the same keys, closed, and the
// same secret lengths.
TEST(Subscriber, TheOpenApiSchemaSaysWhatIsChecked) {
  const nlohmann::json& document = openapi_document();
  const nlohmann::json& schema = document.at("components").at("schemas").at("subscriber");
  EXPECT_EQ(schema.at("additionalProperties"), false);
  nlohmann::json every_key = nlohmann::json::object();
  for (const auto& [key, property] : schema.at("properties").items()) {
    every_key[key] = key == "secret" ? nlohmann::json(kSecret) : nlohmann::json("http://r/");
  }
  EXPECT_EQ(every_key.size(), 4u);
  EXPECT_TRUE(parse_subscriber(every_key).subscriber) << every_key.dump();
  const nlohmann::json& secret = schema.at("properties").at("secret");
  EXPECT_EQ(secret.at("minLength"), kMinSecretLength);
  EXPECT_EQ(secret.at("maxLength"), kMaxSecretLength);
  const nlohmann::json& body = document.at("paths")
                                   .at("/processes/{processID}/execution")
                                   .at("post")
                                   .at("requestBody")
                                   .at("content")
                                   .at("application/json")
                                   .at("schema");
  EXPECT_EQ(body.at("properties").at("subscriber").at("$ref"), "#/components/schemas/subscriber");
}

TEST(HttpUri, SplitsTheAuthorityFromTheTarget) {
  const auto uri = split_http_uri("http://[::1]:8000/a/b?c=d");
  ASSERT_TRUE(uri);
  EXPECT_EQ(uri->host, "::1");
  EXPECT_EQ(uri->port, 8000);
  EXPECT_EQ(uri->target, "/a/b?c=d");
  // Letters and a dotted tail in the brackets (cpp-httplib's URL form took neither).
  EXPECT_EQ(split_http_uri("http://[fd00::1a]:8080/hook")->host, "fd00::1a");
  EXPECT_EQ(split_http_uri("http://[::ffff:127.0.0.1]/")->host, "::ffff:127.0.0.1");
  EXPECT_EQ(split_http_uri("http://receiver.example/")->port, 80);
  EXPECT_EQ(split_http_uri("http://10.0.0.1:1/")->host, "10.0.0.1");
  EXPECT_EQ(split_http_uri("http://host")->target, "/");
  EXPECT_EQ(split_http_uri("http://host?x=1")->target, "/?x=1");
  for (const char* refused : {"http://", "http:///path", "http://user:pw@host/", "http://h/#f",
                              "http://h/a b", "ftp://h/", "HTTP//h"}) {
    EXPECT_FALSE(split_http_uri(refused)) << refused;
  }
}

// The sender's HTTP client reads the port with std::stoi: a port past int, or one that is not a
// port, must be refused at submission, or the delivery thread would throw on it after every
// restart.
TEST(HttpUri, RefusesAuthoritiesThatCannotBeConnectedTo) {
  for (const char* refused :
       {"http://127.0.0.1:4294967296/", "http://127.0.0.1:99999999999/", "http://h:0/",
        "http://h:70000/", "http://h:/x", "http://h:ab/", "http://[::1/x", "http://:80/x",
        "http://a%20b/x", "http://a_b/"}) {
    std::string why;
    EXPECT_FALSE(split_http_uri(refused, &why)) << refused;
    EXPECT_FALSE(why.empty()) << refused;
  }
  EXPECT_TRUE(split_http_uri("http://receiver.example:65535/hook"));
  EXPECT_TRUE(split_http_uri("http://10.0.0.1:1/"));
}

TEST(RetrySchedule, DoublesFromTheFirstBackoffUntilTheBudgetIsSpent) {
  const CallbackOptions options{.retry_s = 10.0, .first_backoff_s = 1.0, .longest_backoff_s = 4.0};
  CallbackDelivery delivery;
  delivery.queued_unix_s = 1000.0;
  EXPECT_EQ(next_step(delivery, 204, 1000.0, options).next, CallbackAttempt::Next::delivered);
  std::vector<double> waits;
  double now = 1000.0;
  for (;; ++delivery.attempts) {
    const CallbackAttempt step = next_step(delivery, 500, now, options);
    if (step.next != CallbackAttempt::Next::retry) {
      EXPECT_EQ(step.next, CallbackAttempt::Next::given_up);
      break;
    }
    waits.push_back(step.next_attempt_unix_s - now);
    now = step.next_attempt_unix_s;
  }
  // 1 + 2 + 4 = 7 s; the next wait (capped at 4 s) would end past the 10 s budget.
  EXPECT_EQ(waits, (std::vector<double>{1.0, 2.0, 4.0}));
}

class CallbackStoreTest : public ::testing::Test {
 protected:
  CallbackStoreTest()
      : directory_(testing::scratch_directory("callbacks")), store_(directory_ / "jobs.sqlite3") {}
  ~CallbackStoreTest() override { std::filesystem::remove_all(directory_); }

  void submit(const std::string& id, std::optional<Subscriber> subscriber) {
    NewJob job{id, "", R"({"steps": 1})", {}, 25.0, "", std::nullopt, std::move(subscriber)};
    ASSERT_TRUE(store_.insert_accepted(job, 10));
  }
  std::vector<std::string> due_events() {
    std::vector<std::string> events;
    for (const auto& due : store_.due_callbacks(4e9, 10)) events.push_back(due.event);
    return events;
  }

  std::filesystem::path directory_;
  JobStore store_;
};

TEST_F(CallbackStoreTest, TransitionsQueueTheSubscribedEventsInOrder) {
  submit("plain", std::nullopt);
  submit("watched", Subscriber{.success_uri = "http://r/done",
                               .failed_uri = {},
                               .in_progress_uri = "http://r/done",
                               .secret = kSecret,
                               .link_base = "http://service"});
  ASSERT_EQ(store_.claim_next()->id, "plain");
  ASSERT_EQ(store_.claim_next()->id, "watched");
  ASSERT_TRUE(store_.mark_successful("plain", "finished"));
  ASSERT_TRUE(store_.mark_successful("watched", "finished"));
  // Both go to one URI: the success waits for the inProgress delivery.
  const auto due = store_.due_callbacks(4e9, 10);
  ASSERT_EQ(due.size(), 1u);
  EXPECT_EQ(due[0].event, "inProgress");
  EXPECT_EQ(due[0].secret, kSecret);
  const auto body = nlohmann::json::parse(due[0].body);
  EXPECT_EQ(body.at("status"), "running") << "the document when the run started";
  EXPECT_EQ(body.at("links").at(0).at("href"), "http://service/jobs/watched");
  store_.record_callback_attempt(due[0].id, {CallbackAttempt::Next::delivered, 0.0, "HTTP 200"});
  EXPECT_EQ(due_events(), std::vector<std::string>{"success"});
}

TEST_F(CallbackStoreTest, AFailureAndADismissalReachTheFailedUriButNotASecondTime) {
  const Subscriber subscriber{.success_uri = {},
                              .failed_uri = "http://r/failed",
                              .in_progress_uri = {},
                              .secret = kSecret,
                              .link_base = ""};
  submit("failing", subscriber);
  submit("dismissed", subscriber);
  ASSERT_TRUE(store_.claim_next());
  ASSERT_TRUE(store_.mark_failed("failing", {FailureReason::numerical_instability, "boom"}));
  ASSERT_TRUE(store_.dismiss("dismissed", "by a test"));
  ASSERT_TRUE(store_.dismiss("failing", "after the end: no second callback"));
  std::vector<std::string> statuses;
  for (const auto& due : store_.due_callbacks(4e9, 10)) {
    statuses.push_back(nlohmann::json::parse(due.body).at("status"));
  }
  std::sort(statuses.begin(), statuses.end());
  EXPECT_EQ(statuses, (std::vector<std::string>{"dismissed", "failed"}));
}

TEST_F(CallbackStoreTest, ARetryWaitsItsTurnAndAGivenUpDeliveryIsDone) {
  submit("a", Subscriber{.success_uri = {},
                         .failed_uri = {},
                         .in_progress_uri = "http://r/",
                         .secret = kSecret,
                         .link_base = ""});
  ASSERT_TRUE(store_.claim_next());
  const auto first = store_.due_callbacks(4e9, 10).at(0);
  store_.record_callback_attempt(first.id, {CallbackAttempt::Next::retry, 5e9, "HTTP 500"});
  EXPECT_TRUE(store_.due_callbacks(4e9, 10).empty()) << "not before its retry time";
  const auto again = store_.due_callbacks(6e9, 10);
  ASSERT_EQ(again.size(), 1u);
  EXPECT_EQ(again[0].attempts, 1);
  store_.record_callback_attempt(first.id, {CallbackAttempt::Next::given_up, 0.0, "HTTP 500"});
  EXPECT_TRUE(store_.due_callbacks(6e9, 10).empty());
}

}  // namespace
}  // namespace slopesph::service
