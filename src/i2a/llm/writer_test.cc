#include "i2a/llm/writer.h"

#include <gtest/gtest.h>

namespace i2a::llm {
namespace {

TEST(ExtractCode, TakesTheFirstFencedPythonBlock) {
  std::string answer =
      "Sure! Here is the program:\n```python\ndef main():\n    PickPlace(1, 2)\n```\n"
      "and another:\n```python\nprint(2)\n```\nHope it helps.";
  EXPECT_EQ(ExtractCode(answer), "def main():\n    PickPlace(1, 2)\n");
}

TEST(ExtractCode, TakesAFenceWithoutALanguage) {
  EXPECT_EQ(ExtractCode("Here:\n```\nx = 1\n```"), "x = 1\n");
}

TEST(ExtractCode, TakesAnUnclosedFenceToTheEnd) {
  // an answer cut at max_tokens
  EXPECT_EQ(ExtractCode("```python\ndef main():\n    x = 1"), "def main():\n    x = 1");
}

TEST(ExtractCode, TakesCodeWithoutAFenceFromItsFirstLine) {
  std::string answer = "The plan is to pick the bowl.\nimport math\ndef main():\n    pass\n";
  EXPECT_EQ(ExtractCode(answer), "import math\ndef main():\n    pass\n");
  EXPECT_EQ(ExtractCode("from x import y\ny()"), "from x import y\ny()\n");
}

TEST(ExtractCode, IsEmptyWithoutCode) {
  EXPECT_EQ(ExtractCode("I cannot do that."), "");
  EXPECT_EQ(ExtractCode(""), "");
  // "define" is prose, not a def line
  EXPECT_EQ(ExtractCode("define the goal first"), "");
}

Request ARequest() {
  Request r;
  r.model = "m";
  r.messages = {{"user", "put the red block in the bowl"}};
  return r;
}

TEST(RequestKey, IsAStableHexSha256) {
  std::string key = RequestKey(ARequest());
  EXPECT_EQ(key.size(), 64u);
  EXPECT_EQ(key.find_first_not_of("0123456789abcdef"), std::string::npos);
  EXPECT_EQ(RequestKey(ARequest()), key);
}

TEST(RequestKey, ChangesWithModelMessagesAndParameters) {
  const std::string key = RequestKey(ARequest());
  Request model = ARequest();
  model.model = "other";
  Request message = ARequest();
  message.messages[0].content += ".";
  Request role = ARequest();
  role.messages[0].role = "system";
  Request more = ARequest();
  more.messages.push_back({"assistant", "ok"});
  Request temperature = ARequest();
  temperature.temperature = 0.7;
  Request tokens = ARequest();
  tokens.max_tokens = 10;
  for (const Request* changed : {&model, &message, &role, &more, &temperature, &tokens}) {
    EXPECT_NE(RequestKey(*changed), key);
  }
}

TEST(RequestKey, IgnoresTheStructuredFactsAChatModelNeverSees) {
  Request r = ARequest();
  r.instruction = "something else";
  r.clicks = 2;
  r.attempt = 3;
  r.last_error = "script: line 1: NameError";
  EXPECT_EQ(RequestKey(r), RequestKey(ARequest()));
}

}  // namespace
}  // namespace i2a::llm
