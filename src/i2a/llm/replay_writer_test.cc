#include "i2a/llm/replay_writer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>
#include <thread>
#include <vector>

#include "i2a/llm/fake_chat_server.h"
#include "i2a/llm/openai_writer.h"

namespace i2a::llm {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// a fresh path under the test's temporary folder, named after the running test
std::string TempPath(const std::string& name) {
  const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
  fs::path folder =
      fs::path(::testing::TempDir()) / "i2a_llm" / test->test_suite_name() / test->name();
  fs::remove_all(folder);
  fs::create_directories(folder);
  return (folder / name).string();
}

void WriteText(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::vector<std::string> ReadLines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

Request ARequest(const std::string& text = "put the red block in the bowl") {
  Request r;
  r.model = "test-model";
  r.messages = {{"user", text}};
  return r;
}

std::string ProgramText(const std::string& content) {
  return "Here you go:\n```python\ndef main():\n    pass  # " + content + "\n```\n";
}

// a live writer without a network: answers with the request's text in a program and counts its
// calls; a request saying "fail" fails
class CountingWriter : public ProgramWriter {
 public:
  std::string name() const override { return "counting"; }
  Answer Write(const Request& request) override {
    ++calls;
    const std::string& content = request.messages.back().content;
    if (content == "fail") throw WriteFailure("llm: timeout after 1 s");
    Answer answer;
    answer.text = ProgramText(content);
    answer.program = ExtractCode(answer.text);
    answer.usage = {static_cast<int>(content.size()), 7};
    return answer;
  }
  std::atomic<int> calls = 0;
};

std::string RecordLine(const Request& request, const std::string& text, int prompt_tokens,
                       int completion_tokens) {
  Json record = {{"key", RequestKey(request)}, {"model", request.model}};
  record["answer"] = {
      {"text", text},
      {"usage", {{"prompt_tokens", prompt_tokens}, {"completion_tokens", completion_tokens}}}};
  return record.dump() + "\n";
}

void ExpectSameAnswer(const Answer& a, const Answer& b) {
  EXPECT_EQ(a.text, b.text);
  EXPECT_EQ(a.program, b.program);
  EXPECT_EQ(a.declined, b.declined);
  EXPECT_EQ(a.usage.prompt_tokens, b.usage.prompt_tokens);
  EXPECT_EQ(a.usage.completion_tokens, b.usage.completion_tokens);
}

std::string InputErrorOf(const std::function<void()>& make) {
  try {
    make();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return "";
}

std::unique_ptr<ProgramWriter> Replay(const std::string& path) {
  return MakeReplayWriter({.name = "replay", .replay_file = path});
}

TEST(ReplayWriter, AnswersARecordedRequest) {
  std::string path = TempPath("answers.jsonl");
  WriteText(path, RecordLine(ARequest("other"), "x", 1, 1) + "\n" +
                      RecordLine(ARequest(), ProgramText("bowl"), 812, 95));
  auto writer = Replay(path);
  EXPECT_EQ(writer->name(), "replay");
  Answer answer = writer->Write(ARequest());
  EXPECT_EQ(answer.text, ProgramText("bowl"));
  EXPECT_EQ(answer.program, ExtractCode(ProgramText("bowl")));
  EXPECT_EQ(answer.usage.prompt_tokens, 812);
  EXPECT_EQ(answer.usage.completion_tokens, 95);
}

TEST(ReplayWriter, AMissIsAFailureNamingTheFileAndTheKey) {
  std::string path = TempPath("answers.jsonl");
  WriteText(path, RecordLine(ARequest(), "def main(): pass", 0, 0));
  Request other = ARequest();
  other.temperature = 0.5;
  try {
    Replay(path)->Write(other);
    FAIL() << "a missing answer was replayed";
  } catch (const WriteFailure& e) {
    EXPECT_EQ(std::string(e.what()), "llm: replay file " + path +
                                         " has no answer for this request (key " +
                                         RequestKey(other).substr(0, 12) + "...)");
  }
}

TEST(ReplayWriter, ARequestOfNoModelIsAnsweredAsOneOfTheRecordedModel) {
  std::string path = TempPath("answers.jsonl");
  WriteText(path, RecordLine(ARequest(), ProgramText("bowl"), 3, 4));
  Request unnamed = ARequest();
  unnamed.model = "";
  EXPECT_EQ(Replay(path)->Write(unnamed).text, ProgramText("bowl"));
  // the recorded model named as --model answers too
  auto named = MakeReplayWriter({.name = "replay", .model = "test-model", .replay_file = path});
  EXPECT_EQ(named->Write(ARequest()).text, ProgramText("bowl"));
}

TEST(ReplayWriter, AnotherModelIsAnInputErrorNamingTheRecordedOne) {
  std::string path = TempPath("answers.jsonl");
  WriteText(path, RecordLine(ARequest(), ProgramText("bowl"), 0, 0));
  EXPECT_EQ(InputErrorOf([&] {
              MakeReplayWriter({.name = "replay", .model = "gpt-4o", .replay_file = path});
            }),
            "replay file '" + path +
                "' was recorded with model 'test-model', not 'gpt-4o': give that --model, or "
                "leave --model out");
  // a file of two models: --model chooses, and none is refused
  Request other = ARequest("other");
  other.model = "other-model";
  WriteText(path, RecordLine(ARequest(), "a", 0, 0) + RecordLine(other, ProgramText("b"), 0, 0));
  EXPECT_THAT(InputErrorOf([&] { Replay(path); }),
              HasSubstr("holds answers of the models 'other-model', 'test-model': give --model"));
  auto chosen = MakeReplayWriter({.name = "replay", .model = "other-model", .replay_file = path});
  EXPECT_EQ(chosen->Write(other).text, ProgramText("b"));
  // a request for a model the file lacks says so when it misses
  Request third = ARequest();
  third.model = "third-model";
  try {
    chosen->Write(third);
    FAIL() << "a request of another model was replayed";
  } catch (const WriteFailure& e) {
    EXPECT_THAT(e.what(), HasSubstr("it was recorded with model 'other-model', 'test-model', not "
                                    "'third-model'"));
  }
}

TEST(ReplayWriter, AMalformedLineIsAnInputErrorNamingTheFileAndTheLine) {
  std::string path = TempPath("answers.jsonl");
  WriteText(path, RecordLine(ARequest(), "a", 0, 0) + "{not json\n" +
                      RecordLine(ARequest("b"), "b", 0, 0));
  EXPECT_THAT(InputErrorOf([&] { Replay(path); }), HasSubstr(path + " line 2"));
  WriteText(path, "\n" + std::string(R"({"key": "abc", "answer": {}})") + "\n");
  EXPECT_THAT(InputErrorOf([&] { Replay(path); }),
              ::testing::AllOf(HasSubstr(path + " line 2"), HasSubstr("answer")));
  WriteText(path, R"({"key": "abc", "answer": {"text": "", "usage": {"prompt_tokens": "a"}}})"
                  "\n");
  EXPECT_THAT(InputErrorOf([&] { Replay(path); }), HasSubstr("prompt_tokens"));
}

TEST(ReplayWriter, NeedsAFile) {
  EXPECT_THAT(InputErrorOf([] { Replay(""); }), HasSubstr("--replay FILE"));
  std::string missing = TempPath("missing.jsonl");
  EXPECT_THAT(InputErrorOf([&] { Replay(missing); }), HasSubstr(missing));
}

TEST(ReplayWriter, SkipsATornLastLine) {
  std::string path = TempPath("answers.jsonl");
  WriteText(path, RecordLine(ARequest(), "def main(): pass", 0, 0) + R"({"key": "ab)");
  EXPECT_EQ(Replay(path)->Write(ARequest()).program, "def main(): pass\n");
}

TEST(CachingWriter, AppendsOneLinePerLiveAnswer) {
  std::string path = TempPath("new/folder/cache.jsonl");
  auto inner = std::make_unique<CountingWriter>();
  CountingWriter& live = *inner;
  auto writer = MakeCachingWriter(std::move(inner), path);
  EXPECT_EQ(writer->name(), "counting");
  Answer first = writer->Write(ARequest("one"));
  writer->Write(ARequest("two"));
  ExpectSameAnswer(writer->Write(ARequest("one")), first);
  EXPECT_EQ(live.calls, 2);
  std::vector<std::string> lines = ReadLines(path);
  ASSERT_EQ(lines.size(), 2u);
  Json record = Json::parse(lines[0]);
  EXPECT_EQ(record["key"], RequestKey(ARequest("one")));
  EXPECT_EQ(record["model"], "test-model");
  EXPECT_EQ(record["messages"], ARequest("one").ChatBody()["messages"]);
  EXPECT_EQ(record["answer"]["text"], ProgramText("one"));
  EXPECT_EQ(record["answer"]["usage"]["prompt_tokens"], 3);
  EXPECT_EQ(record["answer"]["usage"]["completion_tokens"], 7);
}

TEST(CachingWriter, DoesNotCacheFailures) {
  std::string path = TempPath("cache.jsonl");
  auto inner = std::make_unique<CountingWriter>();
  CountingWriter& live = *inner;
  auto writer = MakeCachingWriter(std::move(inner), path);
  for (int i = 0; i < 2; ++i) EXPECT_THROW(writer->Write(ARequest("fail")), WriteFailure);
  EXPECT_EQ(live.calls, 2);
  EXPECT_TRUE(ReadLines(path).empty());
}

TEST(CachingWriter, ASecondWriterAnswersFromTheFileAndAReplayGivesTheSameAnswers) {
  std::string path = TempPath("cache.jsonl");
  FakeChatServer server;
  server.SetHandler([](const ReceivedRequest& request, int) -> ScriptedReply {
    std::string content = Json::parse(request.body)["messages"][0]["content"];
    return {.body = ChatReply(ProgramText(content), 100, 20)};
  });
  WriterOptions options{.name = "openai", .url = server.url(), .model = "test-model"};
  std::vector<Request> requests = {ARequest("one"), ARequest("two")};
  std::vector<Answer> live;
  {
    auto writer = MakeCachingWriter(MakeOpenAiWriter(options), path);
    EXPECT_EQ(writer->name(), "openai");
    for (const Request& r : requests) live.push_back(writer->Write(r));
  }
  ASSERT_EQ(server.received().size(), 2u);
  auto again = MakeCachingWriter(MakeOpenAiWriter(options), path);
  auto replay = Replay(path);
  for (size_t i = 0; i < requests.size(); ++i) {
    ExpectSameAnswer(again->Write(requests[i]), live[i]);
    ExpectSameAnswer(replay->Write(requests[i]), live[i]);
  }
  EXPECT_EQ(server.received().size(), 2u);
  EXPECT_EQ(ReadLines(path).size(), 2u);
}

TEST(CachingWriter, CutsATornLastLineBeforeAppending) {
  std::string path = TempPath("cache.jsonl");
  WriteText(path, RecordLine(ARequest("one"), ProgramText("one"), 1, 1) + R"({"key": "ab)");
  {
    auto writer = MakeCachingWriter(std::make_unique<CountingWriter>(), path);
    writer->Write(ARequest("two"));
  }
  std::vector<std::string> lines = ReadLines(path);
  ASSERT_EQ(lines.size(), 2u);
  for (const std::string& line : lines) EXPECT_NO_THROW(Json::parse(line)) << line;
  auto replay = Replay(path);
  EXPECT_EQ(replay->Write(ARequest("one")).text, ProgramText("one"));
  EXPECT_EQ(replay->Write(ARequest("two")).text, ProgramText("two"));
}

TEST(CachingWriter, EndsALastLineWithoutNewlineBeforeAppending) {
  std::string path = TempPath("cache.jsonl");
  std::string first = RecordLine(ARequest("one"), ProgramText("one"), 1, 1);
  first.pop_back();
  WriteText(path, first);
  MakeCachingWriter(std::make_unique<CountingWriter>(), path)->Write(ARequest("two"));
  EXPECT_EQ(ReadLines(path).size(), 2u);
  EXPECT_EQ(Replay(path)->Write(ARequest("one")).text, ProgramText("one"));
}

TEST(CachingWriter, ConcurrentAnswersDoNotInterleave) {
  std::string path = TempPath("cache.jsonl");
  auto writer = MakeCachingWriter(std::make_unique<CountingWriter>(), path);
  constexpr int kThreads = 8, kEach = 25;
  // answers far longer than a pipe or stream buffer
  const std::string filler(32 * 1024, 'x');
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      for (int i = 0; i < kEach; ++i) {
        writer->Write(ARequest(std::to_string(t) + "/" + std::to_string(i) + filler));
      }
    });
  }
  for (std::thread& thread : threads) thread.join();
  std::vector<std::string> lines = ReadLines(path);
  ASSERT_EQ(lines.size(), static_cast<size_t>(kThreads * kEach));
  std::set<std::string> keys;
  for (const std::string& line : lines) keys.insert(Json::parse(line)["key"].get<std::string>());
  EXPECT_EQ(keys.size(), lines.size());
  EXPECT_EQ(Replay(path)->Write(ARequest("7/24" + filler)).text, ProgramText("7/24" + filler));
}

}  // namespace
}  // namespace i2a::llm
