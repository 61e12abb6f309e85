#include "i2a/llm/openai_writer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <thread>
#include <vector>

#include "i2a/llm/fake_chat_server.h"

namespace i2a::llm {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;
using Clock = std::chrono::steady_clock;

constexpr char kKey[] = "sk-test-5ecret-0123456789abcdef";

double SecondsBetween(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double>(to - from).count();
}

WriterOptions OptionsFor(const FakeChatServer& server) {
  return {.name = "openai",
          .url = server.url(),
          .model = "test-model",
          .timeout_seconds = 5,
          .max_retries = 2,
          .concurrency = 4};
}

Request ARequest(const std::string& text = "put the red block in the bowl") {
  Request r;
  r.model = "test-model";
  r.messages = {{"user", text}};
  r.temperature = 0.2;
  r.max_tokens = 512;
  return r;
}

// the failure message of one Write (the test fails when Write answers)
std::string FailureOf(ProgramWriter& writer, const Request& request = ARequest()) {
  try {
    writer.Write(request);
  } catch (const WriteFailure& e) {
    return e.what();
  }
  ADD_FAILURE() << "Write answered; a failure was expected";
  return "";
}

std::string InputErrorOf(const WriterOptions& options) {
  try {
    MakeOpenAiWriter(options);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "MakeOpenAiWriter accepted the options";
  return "";
}

const char kChattyAnswer[] =
    "Sure! First I find the bowl, then I move the block.\n\n```python\ndef main():\n"
    "    PickPlace(1, 2)\n```\nLet me know if it fails.";

TEST(OpenAiWriter, TakesTheProgramFromAChattyAnswerAndRecordsUsage) {
  FakeChatServer server;
  server.Push({.body = ChatReply(kChattyAnswer, 812, 95)});
  WriterOptions options = OptionsFor(server);
  options.api_key = kKey;
  auto writer = MakeOpenAiWriter(options);
  Answer answer = writer->Write(ARequest());
  EXPECT_EQ(writer->name(), "openai");
  EXPECT_EQ(answer.text, kChattyAnswer);
  EXPECT_EQ(answer.program, "def main():\n    PickPlace(1, 2)\n");
  EXPECT_EQ(answer.usage.prompt_tokens, 812);
  EXPECT_EQ(answer.usage.completion_tokens, 95);
  EXPECT_TRUE(answer.declined.empty());

  ASSERT_EQ(server.received().size(), 1u);
  const ReceivedRequest sent = server.received()[0];
  EXPECT_EQ(sent.path, "/v1/chat/completions");
  EXPECT_EQ(Json::parse(sent.body), ARequest().ChatBody());
  auto auth = sent.headers.find("Authorization");
  ASSERT_NE(auth, sent.headers.end());
  EXPECT_EQ(auth->second, std::string("Bearer ") + kKey);
}

TEST(OpenAiWriter, TakesAProgramWithoutAFence) {
  FakeChatServer server;
  server.Push({.body = ChatReply("Here it is.\ndef main():\n    pass\n")});
  Answer answer = MakeOpenAiWriter(OptionsFor(server))->Write(ARequest());
  EXPECT_EQ(answer.program, "def main():\n    pass\n");
  // usage the server left out counts 0
  FakeChatServer bare;
  bare.Push({.body = R"({"choices": [{"message": {"content": "def main(): pass"}}]})"});
  Answer no_usage = MakeOpenAiWriter(OptionsFor(bare))->Write(ARequest());
  EXPECT_EQ(no_usage.usage.prompt_tokens, 0);
  EXPECT_EQ(no_usage.usage.completion_tokens, 0);
}

TEST(OpenAiWriter, SendsNoAuthorizationWithoutAKeyAndTheOptionsModelWhenTheRequestHasNone) {
  FakeChatServer server;
  server.Push({.body = ChatReply("def main(): pass")});
  Request request = ARequest();
  request.model.clear();
  MakeOpenAiWriter(OptionsFor(server))->Write(request);
  const ReceivedRequest sent = server.received().at(0);
  EXPECT_EQ(sent.headers.count("Authorization"), 0u);
  EXPECT_EQ(Json::parse(sent.body)["model"], "test-model");
}

TEST(OpenAiWriter, WaitsOutRetryAfterOn429ThenAnswers) {
  FakeChatServer server;
  server.Push({.status = 429,
               .body = R"({"error": {"message": "rate limit reached"}})",
               .headers = {{"Retry-After", "1"}}});
  server.Push({.body = ChatReply("def main(): pass")});
  Answer answer = MakeOpenAiWriter(OptionsFor(server))->Write(ARequest());
  EXPECT_EQ(answer.program, "def main(): pass\n");
  std::vector<ReceivedRequest> got = server.received();
  ASSERT_EQ(got.size(), 2u);
  EXPECT_GE(SecondsBetween(got[0].arrival, got[1].arrival), 0.95);
  EXPECT_LT(SecondsBetween(got[0].arrival, got[1].arrival), 2.5);
}

TEST(OpenAiWriter, RetryAfterHoldsBackTheOtherThreadsToo) {
  FakeChatServer server;
  server.SetHandler([](const ReceivedRequest&, int index) -> ScriptedReply {
    if (index == 0) return {.status = 429, .body = "{}", .headers = {{"Retry-After", "1"}}};
    return {.body = ChatReply("def main(): pass")};
  });
  auto writer = MakeOpenAiWriter(OptionsFor(server));
  std::thread first([&] { writer->Write(ARequest("first")); });
  // the second starts once the first has had its 429
  while (server.received().empty()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  writer->Write(ARequest("second"));
  first.join();
  std::vector<ReceivedRequest> got = server.received();
  ASSERT_EQ(got.size(), 3u);
  for (size_t i = 1; i < got.size(); ++i) {
    EXPECT_GE(SecondsBetween(got[0].arrival, got[i].arrival), 0.95) << "request " << i;
  }
}

TEST(OpenAiWriter, RetriesAServerErrorWithBackoffThenAnswers) {
  FakeChatServer server;
  server.Push({.status = 503, .body = "loading model"});
  server.Push({.body = ChatReply("def main(): pass")});
  Answer answer = MakeOpenAiWriter(OptionsFor(server))->Write(ARequest());
  EXPECT_EQ(answer.program, "def main(): pass\n");
  std::vector<ReceivedRequest> got = server.received();
  ASSERT_EQ(got.size(), 2u);
  EXPECT_GE(SecondsBetween(got[0].arrival, got[1].arrival), 0.45);  // the first backoff
}

TEST(OpenAiWriter, APersistentServerErrorFailsAfterMaxRetries) {
  FakeChatServer server;
  server.SetHandler([](const ReceivedRequest&, int) -> ScriptedReply {
    return {.status = 500, .body = R"({"error": {"message": "model\n overloaded"}})"};
  });
  WriterOptions options = OptionsFor(server);
  options.max_retries = 2;
  EXPECT_EQ(FailureOf(*MakeOpenAiWriter(options)),
            "llm: HTTP 500 after 3 attempts: model overloaded");
  EXPECT_EQ(server.received().size(), 3u);
}

TEST(OpenAiWriter, AnotherClientErrorFailsAtOnceWithTheServersWords) {
  FakeChatServer server;
  server.Push({.status = 404, .body = R"({"error": "model 'test-model' not found"})"});
  EXPECT_EQ(FailureOf(*MakeOpenAiWriter(OptionsFor(server))),
            "llm: HTTP 404: model 'test-model' not found");
  EXPECT_EQ(server.received().size(), 1u);
}

TEST(OpenAiWriter, TimesOutOnASlowServer) {
  FakeChatServer server;
  server.Push({.body = ChatReply("def main(): pass"), .delay_seconds = 5});
  WriterOptions options = OptionsFor(server);
  options.timeout_seconds = 0.5;
  Clock::time_point start = Clock::now();
  std::string failure = FailureOf(*MakeOpenAiWriter(options));
  EXPECT_THAT(failure, StartsWith("llm: timeout after 0.5 s"));
  EXPECT_THAT(failure, HasSubstr("127.0.0.1:" + std::to_string(server.port())));
  EXPECT_LT(SecondsBetween(start, Clock::now()), 2.0);
  EXPECT_EQ(server.received().size(), 1u);  // a timeout is not retried
}

TEST(OpenAiWriter, MalformedJsonIsAFailure) {
  FakeChatServer server;
  server.Push({.body = "<html>Bad gateway</html>"});
  EXPECT_EQ(FailureOf(*MakeOpenAiWriter(OptionsFor(server))),
            "llm: the server's reply is not JSON: <html>Bad gateway</html>");
}

TEST(OpenAiWriter, QuotesAServerShortAndAsValidUtf8) {
  FakeChatServer server;
  // 300 two-byte characters, then bytes that are not UTF-8
  std::string long_text;
  for (int i = 0; i < 300; ++i) long_text += "\xc3\xa9";
  server.Push({.status = 400, .body = long_text});
  server.Push({.status = 400, .body = "bad \xff\xfe bytes"});
  auto writer = MakeOpenAiWriter(OptionsFor(server));
  for (int i = 0; i < 2; ++i) {
    std::string failure = FailureOf(*writer);
    EXPECT_LT(failure.size(), 250u);
    EXPECT_NO_THROW(Json(failure).dump()) << failure;  // records hold failures as JSON text
  }
}

TEST(OpenAiWriter, AReplyWithoutContentIsAFailure) {
  FakeChatServer server;
  server.Push({.body = R"({"choices": []})"});
  server.Push({.body = R"({"choices": [{"message": {"content": null}}]})"});
  auto writer = MakeOpenAiWriter(OptionsFor(server));
  for (int i = 0; i < 2; ++i) {
    EXPECT_THAT(FailureOf(*writer),
                StartsWith("llm: the server's reply has no choices[0].message.content"));
  }
}

TEST(OpenAiWriter, AnEmptyAnswerIsAFailure) {
  FakeChatServer server;
  server.Push(
      {.body = R"({"choices": [{"message": {"content": " \n"}, "finish_reason": "length"}]})"});
  EXPECT_EQ(FailureOf(*MakeOpenAiWriter(OptionsFor(server))),
            "llm: the model's answer is empty (finish_reason: length)");
}

TEST(OpenAiWriter, AnAnswerWithoutCodeIsAFailure) {
  FakeChatServer server;
  server.Push({.body = ChatReply("I am sorry,\nI cannot help with that.")});
  EXPECT_THAT(FailureOf(*MakeOpenAiWriter(OptionsFor(server))),
              ::testing::AllOf(StartsWith("llm: the model's answer holds no code"),
                               HasSubstr("I am sorry, I cannot help with that.")));
}

TEST(OpenAiWriter, ARefusedKeyFailsAtOnce) {
  for (int status : {401, 403}) {
    FakeChatServer server;
    server.SetHandler([&](const ReceivedRequest&, int) -> ScriptedReply {
      return {.status = status, .body = R"({"error": {"message": "Incorrect API key"}})"};
    });
    WriterOptions options = OptionsFor(server);
    options.api_key = kKey;
    EXPECT_EQ(FailureOf(*MakeOpenAiWriter(options)),
              "llm: HTTP " + std::to_string(status) + ": the server refused the API key");
    EXPECT_EQ(server.received().size(), 1u);
  }
  FakeChatServer server;
  server.Push({.status = 401, .body = "{}"});
  EXPECT_EQ(FailureOf(*MakeOpenAiWriter(OptionsFor(server))),
            "llm: HTTP 401: the server wants an API key (set OPENAI_API_KEY)");
}

TEST(OpenAiWriter, ARefusedConnectionNamesHostAndPort) {
  int port = 0;
  {
    FakeChatServer gone;  // a port that was free a moment ago, with nothing on it now
    port = gone.port();
  }
  WriterOptions options{
      .name = "openai", .url = "http://127.0.0.1:" + std::to_string(port) + "/v1", .model = "m"};
  EXPECT_EQ(FailureOf(*MakeOpenAiWriter(options)),
            "llm: cannot connect to 127.0.0.1:" + std::to_string(port) + " (connection refused)");
}

TEST(OpenAiWriter, TheKeyAppearsInNoOutput) {
  const std::string key = kKey;
  // a server that echoes the key back wherever it can
  FakeChatServer server;
  server.Push({.status = 401, .body = R"({"error": {"message": "bad key )" + key + R"("}})"});
  server.Push({.status = 500, .body = "no " + key});
  server.Push({.status = 400, .body = "no " + key});
  server.Push({.body = "not json " + key});
  server.Push({.body = R"({"choices": [], "echo": ")" + key + R"("})"});
  server.Push({.body = ChatReply("no code, just " + key)});
  server.Push({.body = ChatReply("```python\nkey = '" + key + "'\n```")});
  WriterOptions options = OptionsFor(server);
  options.api_key = key;
  options.max_retries = 0;
  options.timeout_seconds = 0.5;
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  auto writer = MakeOpenAiWriter(options);
  std::vector<std::string> outputs;
  for (int i = 0; i < 6; ++i) outputs.push_back(FailureOf(*writer));
  Answer answer = writer->Write(ARequest());
  outputs.push_back(answer.text);
  outputs.push_back(answer.program);
  server.Push({.body = ChatReply("def main(): pass"), .delay_seconds = 3});
  outputs.push_back(FailureOf(*writer));  // a timeout
  // a key in a bad url is not quoted back
  WriterOptions bad_url = options;
  bad_url.url = "ftp://user:" + key + "@host/v1";
  outputs.push_back(InputErrorOf(bad_url));
  bad_url.url = "http://user:" + key + "@host/v1";
  outputs.push_back(InputErrorOf(bad_url));
  outputs.push_back(::testing::internal::GetCapturedStdout());
  outputs.push_back(::testing::internal::GetCapturedStderr());
  ASSERT_EQ(server.received().size(), 8u);
  for (const std::string& output : outputs) EXPECT_THAT(output, Not(HasSubstr(key)));
  EXPECT_THAT(outputs[0], StartsWith("llm: HTTP 401"));
  EXPECT_THAT(outputs[6], HasSubstr("key = '[api key]'"));
}

TEST(OpenAiWriter, ConcurrencyBoundsTheRequestsInFlight) {
  FakeChatServer server;
  server.SetHandler([](const ReceivedRequest&, int) -> ScriptedReply {
    return {.body = ChatReply("def main(): pass"), .delay_seconds = 0.2};
  });
  WriterOptions options = OptionsFor(server);
  options.concurrency = 2;
  auto writer = MakeOpenAiWriter(options);
  std::vector<std::thread> workers;
  for (int i = 0; i < 6; ++i) {
    workers.emplace_back([&writer, i] { writer->Write(ARequest("task " + std::to_string(i))); });
  }
  for (std::thread& worker : workers) worker.join();
  EXPECT_EQ(server.received().size(), 6u);
  EXPECT_EQ(server.max_in_flight(), 2);
}

TEST(OpenAiWriter, RejectsBadOptions) {
  WriterOptions options{.name = "openai", .url = "http://127.0.0.1:8080/v1", .model = "m"};
  EXPECT_NO_THROW(MakeOpenAiWriter(options));
  WriterOptions no_url = options;
  no_url.url.clear();
  EXPECT_THAT(InputErrorOf(no_url),
              ::testing::AllOf(HasSubstr("--llm-url"), HasSubstr("OPENAI_BASE_URL")));
  for (const char* url : {"ftp://host/v1", "127.0.0.1:8080/v1", "http://", "http://host:0/v1",
                          "http://host:99999/v1", "http://host:port/v1"}) {
    WriterOptions bad = options;
    bad.url = url;
    EXPECT_THAT(InputErrorOf(bad), HasSubstr("--llm-url")) << url;
  }
  WriterOptions no_model = options;
  no_model.model.clear();
  EXPECT_THAT(InputErrorOf(no_model), HasSubstr("--model"));
  WriterOptions no_time = options;
  no_time.timeout_seconds = 0;
  EXPECT_THAT(InputErrorOf(no_time), HasSubstr("timeout"));
  WriterOptions no_slots = options;
  no_slots.concurrency = 0;
  EXPECT_THAT(InputErrorOf(no_slots), HasSubstr("in flight"));
  WriterOptions negative_retries = options;
  negative_retries.max_retries = -1;
  EXPECT_THAT(InputErrorOf(negative_retries), HasSubstr("retries"));
}

TEST(OpenAiWriter, TakesHttpsAndIpv6BaseUrls) {
  for (const char* url : {"https://api.example.com/v1", "HTTP://[::1]:8080/v1/", "http://host"}) {
    WriterOptions options{.name = "openai", .url = url, .model = "m"};
    EXPECT_NO_THROW(MakeOpenAiWriter(options)) << url;
  }
}

}  // namespace
}  // namespace i2a::llm
