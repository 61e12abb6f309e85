#include "i2a/llm/openai_writer.h"

#include "i2a/core/http_client.h"

namespace i2a::llm {
namespace {

using http::IsBlank;
using http::OneLine;

std::string StringAt(const Json& json, const char* pointer) {
  Json::json_pointer at(pointer);
  return json.contains(at) && json[at].is_string() ? json[at].get<std::string>() : "";
}

int IntAt(const Json& json, const char* pointer) {
  Json::json_pointer at(pointer);
  return json.contains(at) && json[at].is_number_integer() ? json[at].get<int>() : 0;
}

http::ClientOptions ClientOptions(const WriterOptions& o) {
  return {.url = o.url,
          .api_key = o.api_key,
          .timeout_seconds = o.timeout_seconds,
          .max_retries = o.max_retries,
          .concurrency = o.concurrency};
}

class OpenAiWriter : public ProgramWriter {
 public:
  explicit OpenAiWriter(const WriterOptions& options)
      : model_(options.model), client_(ClientOptions(options)) {}

  std::string name() const override { return "openai"; }

  Answer Write(const Request& request) override {
    Json chat = request.ChatBody();
    if (request.model.empty()) chat["model"] = model_;
    http::Reply reply;
    try {
      reply = client_.Post("/chat/completions", chat.dump(), "application/json");
    } catch (const http::RequestFailure& e) {
      throw WriteFailure(std::string("llm: ") + e.what());
    }
    return ReadAnswer(reply.body);
  }

 private:
  // every failure passes here, so none can carry the key
  WriteFailure Failure(const std::string& reason) const {
    return WriteFailure(client_.Hide("llm: " + reason));
  }

  Answer ReadAnswer(const std::string& body) const {
    Json reply = Json::parse(body, nullptr, false);
    if (reply.is_discarded()) throw Failure("the server's reply is not JSON: " + OneLine(body));
    static const Json::json_pointer kContent("/choices/0/message/content");
    if (!reply.contains(kContent) || !reply[kContent].is_string()) {
      throw Failure("the server's reply has no choices[0].message.content: " + OneLine(body));
    }
    Answer answer;
    answer.text = client_.Hide(reply[kContent].get<std::string>());
    if (IsBlank(answer.text)) {
      std::string finish = StringAt(reply, "/choices/0/finish_reason");
      throw Failure("the model's answer is empty" +
                    (finish.empty() ? "" : " (finish_reason: " + finish + ")"));
    }
    answer.program = ExtractCode(answer.text);
    if (IsBlank(answer.program)) {
      throw Failure(
          "the model's answer holds no code (no ``` block, no line starting with def, "
          "import or from): " +
          OneLine(answer.text));
    }
    answer.usage.prompt_tokens = IntAt(reply, "/usage/prompt_tokens");
    answer.usage.completion_tokens = IntAt(reply, "/usage/completion_tokens");
    return answer;
  }

  const std::string model_;
  http::Client client_;
};

}  // namespace

std::unique_ptr<ProgramWriter> MakeOpenAiWriter(const WriterOptions& options) {
  if (options.url.empty()) {
    throw InputError(
        "the openai planner needs a server URL: give --llm-url URL or set "
        "OPENAI_BASE_URL (e.g. http://127.0.0.1:8080/v1)");
  }
  if (options.model.empty()) {
    throw InputError("the openai planner needs a model name: give --model NAME");
  }
  return std::make_unique<OpenAiWriter>(options);
}

}  // namespace i2a::llm
