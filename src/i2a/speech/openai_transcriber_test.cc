#include "i2a/speech/openai_transcriber.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "i2a/core/fake_http_server.h"

namespace i2a::speech {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

Audio ShortAudio() { return {std::vector<int16_t>(kSampleRate / 2, 100)}; }

RecogniserOptions Options(const FakeHttpServer& server) {
  return {.name = "openai", .url = server.url(), .timeout_seconds = 5, .max_retries = 2};
}

std::string FailureOf(Recogniser& asr) {
  try {
    asr.Transcribe(ShortAudio());
  } catch (const TranscriptionFailure& e) {
    return e.what();
  }
  return "(no failure)";
}

std::string InputErrorOf(const RecogniserOptions& o) {
  try {
    MakeOpenAiTranscriber(o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(OpenAiTranscriber, SendsTheAudioAsAMultipartFormAndReadsTheText) {
  FakeHttpServer server;
  server.Push({.body = R"({"text": " Put the red heart\ninto the green bowl. "})"});
  RecogniserOptions o = Options(server);
  o.api_key = "sk-test";
  o.model = "whisper-large";
  Transcript t = MakeOpenAiTranscriber(o)->Transcribe(ShortAudio());
  EXPECT_EQ(t.text, "Put the red heart into the green bowl.");
  EXPECT_EQ(t.asr, "openai");
  EXPECT_FALSE(t.confidence.has_value());

  ReceivedRequest sent = server.received().at(0);
  EXPECT_EQ(sent.path, "/v1/audio/transcriptions");
  EXPECT_EQ(sent.files.find("model")->second.content, "whisper-large");
  EXPECT_EQ(sent.files.find("response_format")->second.content, "json");
  const auto& file = sent.files.find("file")->second;
  EXPECT_EQ(file.content_type, "audio/wav");
  EXPECT_EQ(ParseWav(file.content, file.filename).samples, ShortAudio().samples);
  auto auth = sent.headers.find("Authorization");
  ASSERT_NE(auth, sent.headers.end());
  EXPECT_EQ(auth->second, "Bearer sk-test");
}

TEST(OpenAiTranscriber, TakesAConfidenceFromLogProbabilitiesWhenTheReplyHasThem) {
  FakeHttpServer server;
  server.Push({.body = R"({"text": "stop", "logprobs": [{"token": "stop", "logprob": 0}]})"});
  server.Push({.body = R"({"text": "stop", "segments": [{"avg_logprob": -0.5},
                                                           {"avg_logprob": "?"}]})"});
  auto asr = MakeOpenAiTranscriber(Options(server));
  EXPECT_DOUBLE_EQ(*asr->Transcribe(ShortAudio()).confidence, 1.0);
  EXPECT_NEAR(*asr->Transcribe(ShortAudio()).confidence, std::exp(-0.5), 1e-12);
}

TEST(OpenAiTranscriber, RetriesServerErrorsThenFailsWithTheServersMessage) {
  FakeHttpServer server;
  server.Push({.status = 500, .body = R"({"error": {"message": "model is loading"}})"});
  server.Push({.status = 503, .body = "busy", .headers = {{"Retry-After", "0"}}});
  server.Push({.body = R"({"text": "rotate the red heart sixty degrees"})"});
  auto asr = MakeOpenAiTranscriber(Options(server));
  EXPECT_EQ(asr->Transcribe(ShortAudio()).text, "rotate the red heart sixty degrees");
  EXPECT_EQ(server.received().size(), 3u);

  for (int i = 0; i < 3; ++i) {
    server.Push({.status = 500, .body = R"({"error": {"message": "out of memory"}})"});
  }
  EXPECT_EQ(FailureOf(*asr), "asr: HTTP 500 after 3 attempts: out of memory");
}

TEST(OpenAiTranscriber, GivesUpOnASlowServerAfterItsTimeout) {
  FakeHttpServer server;
  server.Push({.body = R"({"text": "too late"})", .delay_seconds = 5});
  RecogniserOptions o = Options(server);
  o.timeout_seconds = 0.3;
  auto asr = MakeOpenAiTranscriber(o);
  EXPECT_EQ(FailureOf(*asr), "asr: timeout after 0.3 s waiting for the answer of 127.0.0.1:" +
                                 std::to_string(server.port()));
  EXPECT_EQ(server.received().size(), 1u);  // timeouts are not retried
}

TEST(OpenAiTranscriber, NamesRepliesItCannotRead) {
  FakeHttpServer server;
  server.Push({.body = "<html>hello</html>"});
  server.Push({.body = R"({"transcript": "put"})"});
  server.Push({.status = 401, .body = "bad key sk-secret"});
  server.Push({.status = 404, .body = R"({"error": "no such route"})"});
  server.Push({.body = R"({"text": "you said sk-secret"})"});
  RecogniserOptions o = Options(server);
  o.api_key = "sk-secret";
  auto asr = MakeOpenAiTranscriber(o);
  EXPECT_EQ(FailureOf(*asr), "asr: the server's reply is not JSON: <html>hello</html>");
  EXPECT_EQ(FailureOf(*asr), R"(asr: the server's reply has no text: {"transcript": "put"})");
  EXPECT_EQ(FailureOf(*asr), "asr: HTTP 401: the server refused the API key");
  EXPECT_EQ(FailureOf(*asr), "asr: HTTP 404: no such route");
  EXPECT_THAT(asr->Transcribe(ShortAudio()).text, Not(HasSubstr("sk-secret")));
}

TEST(OpenAiTranscriber, RejectsBadOptions) {
  RecogniserOptions o{.name = "openai", .url = "http://127.0.0.1:8081/v1"};
  EXPECT_NO_THROW(MakeOpenAiTranscriber(o));
  RecogniserOptions no_url = o;
  no_url.url.clear();
  EXPECT_THAT(InputErrorOf(no_url), HasSubstr("--asr-url"));
  RecogniserOptions bad_url = o;
  bad_url.url = "ftp://host/v1";
  EXPECT_THAT(InputErrorOf(bad_url), HasSubstr("--asr-url must start with http://"));
  RecogniserOptions no_model = o;
  no_model.model.clear();
  EXPECT_THAT(InputErrorOf(no_model), HasSubstr("--asr-model"));
  RecogniserOptions no_time = o;
  no_time.timeout_seconds = 0;
  EXPECT_THAT(InputErrorOf(no_time), HasSubstr("the asr timeout must be more than 0 s"));
}

}  // namespace
}  // namespace i2a::speech
