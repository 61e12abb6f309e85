// Whole episodes with the openai writer against a chat-completions server started inside the
// test (127.0.0.1, a free port): repair after an interpreter error, rate limits, each way the
// server can fail, the API key kept out of every output, and a recorded run replayed exactly.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>

#include "i2a/agent/episode_runner.h"
#include "i2a/agent/test_programs.h"
#include "i2a/llm/fake_chat_server.h"
#include "i2a/llm/prompt.h"

namespace i2a::agent {
namespace {

const char* const kKey = "sk-test-4f9a1c77e2b0d35e";

const std::string kChattyMisspelt =
    "Sure! To put the object into the base, I find both with CLIP and then pick and place:\n\n" +
    Fenced(PutProgram("CLIPRetreival")) + "\nLet me know if you need anything else!";
const std::string kRepaired =
    "You are right, the name is CLIPRetrieval:\n\n" + Fenced(PutProgram());

EpisodeOptions OpenAi(const llm::FakeChatServer& server) {
  EpisodeOptions o{.task = "visual_manipulation", .seed = 5, .planner = "openai"};
  o.writer.url = server.url();
  o.writer.model = "test-model";
  o.writer.api_key = kKey;
  o.writer.timeout_seconds = 1;
  o.writer.max_retries = 2;
  return o;
}

// the user messages of a request the server received
std::vector<std::string> UserMessages(const llm::ReceivedRequest& r) {
  std::vector<std::string> out;
  Json body = ParseJson(r.body, "request");
  for (const Json& m : body["messages"]) {
    if (m["role"] == "user") out.push_back(m["content"]);
  }
  return out;
}

TEST(ChatServer, ChattyMisspeltAnswerIsRepairedOnTheSecondAttempt) {
  llm::FakeChatServer server;
  server.Push({.body = llm::ChatReply(kChattyMisspelt, 2100, 180)});
  server.Push({.body = llm::ChatReply(kRepaired, 2400, 150)});
  EpisodeRecord r = RunEpisode(OpenAi(server));
  EXPECT_TRUE(r.success) << r.failure.value_or("");
  ASSERT_EQ(r.attempts, 2);
  EXPECT_EQ(r.planner, "openai");
  EXPECT_EQ(*r.tries[0].error,
            "script: line 6: NameError: name 'CLIPRetreival' is not defined. Did you mean: "
            "'CLIPRetrieval'?");
  EXPECT_EQ(r.tries[0].prompt_tokens, 2100);
  EXPECT_EQ(r.tries[1].completion_tokens, 150);
  ASSERT_EQ(server.received().size(), 2u);
  std::vector<std::string> follow_up = UserMessages(server.received()[1]);
  ASSERT_EQ(follow_up.size(), 2u);
  EXPECT_NE(follow_up[1].find("Your program failed: script: line 6: NameError: name "
                              "'CLIPRetreival' is not defined"),
            std::string::npos);
  // the first prompt is the whole prompt, with the API listed from the registrations
  EXPECT_NE(follow_up[0].find("CLIPRetrieval(objs, query, pre_obj1=None, pre_obj2=None)"),
            std::string::npos);
  EXPECT_NE(follow_up[0].find("Instruction: Put the {dragged_obj} into the {base_obj}."),
            std::string::npos);
}

TEST(ChatServer, RateLimitIsWaitedOut) {
  llm::FakeChatServer server;
  server.Push({.status = 429, .body = "slow down", .headers = {{"Retry-After", "1"}}});
  server.Push({.body = llm::ChatReply(kRepaired)});
  EpisodeRecord r = RunEpisode(OpenAi(server));
  EXPECT_TRUE(r.success) << r.failure.value_or("");
  EXPECT_EQ(r.attempts, 1);
  EXPECT_GE(r.tries[0].ms, 900);
}

TEST(ChatServer, EachServerFailureEndsWithItsLlmReason) {
  struct Case {
    const char* name;
    std::vector<llm::ScriptedReply> replies;
    const char* failure_prefix;
  };
  std::vector<Case> cases = {
      {"persistent 500",
       {{.status = 500, .body = "boom"},
        {.status = 500, .body = "boom"},
        {.status = 500, .body = "boom"}},
       "llm: HTTP 500 after 3 attempts"},
      {"timeout", {{.body = llm::ChatReply(kRepaired), .delay_seconds = 3}}, "llm: timeout"},
      {"malformed JSON", {{.body = "{\"choices\": [ oops"}}, "llm: "},
      {"401", {{.status = 401, .body = std::string("bad key ") + kKey}}, "llm: HTTP 401"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    llm::FakeChatServer server;
    for (const llm::ScriptedReply& reply : c.replies) server.Push(reply);
    EpisodeRecord r = RunEpisode(OpenAi(server));
    EXPECT_FALSE(r.success);
    EXPECT_EQ(r.steps, 0);
    EXPECT_FALSE(r.program.has_value());
    EXPECT_EQ(r.failure.value_or("").rfind(c.failure_prefix, 0), 0u) << r.failure.value_or("");
    EXPECT_EQ(r.attempts, 1);
    EXPECT_EQ(r.ToJson().dump().find(kKey), std::string::npos);
  }
}

TEST(ChatServer, TheKeyIsSentToTheServerAndNowhereElse) {
  llm::FakeChatServer server;
  // a server that quotes the key back in its answer
  server.Push({.body = llm::ChatReply(kChattyMisspelt + "\nYour key: " + kKey)});
  server.Push({.body = llm::ChatReply(kRepaired)});
  EpisodeRecord r = RunEpisode(OpenAi(server));
  ASSERT_EQ(server.received().size(), 2u);
  EXPECT_EQ(server.received()[0].headers.find("Authorization")->second,
            std::string("Bearer ") + kKey);
  EXPECT_EQ(r.ToJson().dump().find(kKey), std::string::npos);
  // nor does it travel back to the server in the chat
  EXPECT_EQ(server.received()[1].body.find(kKey), std::string::npos);
}

TEST(ChatServer, ARecordedRunReplaysToAnIdenticalRecord) {
  std::string cache = testing::TempDir() + "/chat_cache.jsonl";
  std::filesystem::remove(cache);
  Json live;
  {
    llm::FakeChatServer server;
    server.Push({.body = llm::ChatReply(kChattyMisspelt, 2000, 100)});
    server.Push({.body = llm::ChatReply(kRepaired, 2300, 90)});
    EpisodeOptions o = OpenAi(server);
    o.writer.cache_file = cache;
    live = RunEpisode(o).ToJson();
  }
  // the server is gone: every answer comes from the file
  EpisodeOptions o{.task = "visual_manipulation", .seed = 5, .planner = "replay"};
  o.writer.model = "test-model";
  o.writer.replay_file = cache;
  Json replayed = RunEpisode(o).ToJson();
  for (Json* j : {&live, &replayed}) {
    j->erase("timings_ms");
    j->erase("planner");
    for (Json& t : (*j)["tries"]) t.erase("ms");
  }
  EXPECT_EQ(live, replayed);
  EXPECT_EQ(live["attempts"], 2);
  // a request the file does not hold is an error, not a live call
  o.instruction = "Put the {dragged_obj} onto the {base_obj}.";
  EpisodeRecord other = RunEpisode(o);
  EXPECT_EQ(other.failure.value_or("").rfind("llm: replay file", 0), 0u)
      << other.failure.value_or("");
}

// The prompt-style ablation needs a language model; what can be checked without one is that the
// three styles send three different prompts and that a recorded run of each replays from its own
// answers, never another style's.
TEST(ChatServer, EachPromptStyleSendsItsOwnPromptAndReplaysItsOwnAnswer) {
  std::string cache = testing::TempDir() + "/style_cache.jsonl";
  std::filesystem::remove(cache);
  std::map<std::string, std::string> prompts;
  {
    llm::FakeChatServer server;
    for (const std::string& style : llm::PromptStyles()) {
      server.Push({.body = llm::ChatReply(Fenced("# for the " + style + " prompt\n" + PutProgram()))});
      EpisodeOptions o = OpenAi(server);
      o.prompt_style = style;
      o.writer.cache_file = cache;
      EpisodeRecord r = RunEpisode(o);
      EXPECT_TRUE(r.success) << style << ": " << r.failure.value_or("");
      prompts[style] = UserMessages(server.received().back()).at(0);
    }
  }
  ASSERT_EQ(prompts.size(), 3u);
  const std::string signature = "CLIPRetrieval(objs, query, pre_obj1=None, pre_obj2=None)";
  const std::string example = "def main_1() -> dict:";
  auto holds = [&](const std::string& style, const std::string& part) {
    return prompts[style].find(part) != std::string::npos;
  };
  EXPECT_TRUE(holds("full", signature) && holds("full", example));
  EXPECT_TRUE(holds("api", signature) && !holds("api", example));
  EXPECT_TRUE(!holds("examples", signature) && holds("examples", example));
  EXPECT_NE(prompts["full"], prompts["api"]);
  EXPECT_NE(prompts["full"], prompts["examples"]);
  EXPECT_NE(prompts["api"], prompts["examples"]);
  // the server is gone: each style's episode gets back the answer to its own prompt
  for (const std::string& style : llm::PromptStyles()) {
    EpisodeOptions o{.task = "visual_manipulation", .seed = 5, .planner = "replay"};
    o.prompt_style = style;
    o.writer.model = "test-model";
    o.writer.replay_file = cache;
    EpisodeRecord r = RunEpisode(o);
    EXPECT_TRUE(r.success) << style << ": " << r.failure.value_or("");
    ASSERT_EQ(r.tries.size(), 1u);
    EXPECT_EQ(r.tries[0].program.value_or("").rfind("# for the " + style + " prompt\n", 0), 0u)
        << r.tries[0].program.value_or("");
  }
}

}  // namespace
}  // namespace i2a::agent
