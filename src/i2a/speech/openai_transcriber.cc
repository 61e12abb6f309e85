#include "i2a/speech/openai_transcriber.h"

#include <algorithm>
#include <cmath>

#include "i2a/core/http_client.h"
#include "i2a/core/json.h"
#include "i2a/core/timer.h"

namespace i2a::speech {
namespace {

struct Form {
  std::string body;
  std::string content_type;
};

// a multipart/form-data body of text fields and one WAV file; the boundary is one the file's
// bytes do not hold
Form MultipartForm(const std::vector<std::pair<std::string, std::string>>& fields,
                   const std::string& wav) {
  std::string boundary = "i2a-audio-boundary";
  for (int n = 1; wav.find(boundary) != std::string::npos; ++n) {
    boundary = "i2a-audio-boundary-" + std::to_string(n);
  }
  std::string body;
  for (const auto& [name, value] : fields) {
    body += "--" + boundary + "\r\nContent-Disposition: form-data; name=\"" + name + "\"\r\n\r\n" +
            value + "\r\n";
  }
  body += "--" + boundary +
          "\r\nContent-Disposition: form-data; name=\"file\"; filename=\"instruction.wav\"\r\n"
          "Content-Type: audio/wav\r\n\r\n" +
          wav + "\r\n--" + boundary + "--\r\n";
  return {body, "multipart/form-data; boundary=" + boundary};
}

// the mean of exp(field) over the array's objects whose `field` is a number; none without any
std::optional<double> MeanProbability(const Json& reply, const char* array, const char* field) {
  if (!reply.contains(array) || !reply[array].is_array()) return std::nullopt;
  double sum = 0;
  int n = 0;
  for (const Json& item : reply[array]) {
    if (!item.is_object() || !item.contains(field) || !item[field].is_number()) continue;
    double log_probability = item[field].get<double>();
    if (!std::isfinite(log_probability)) continue;
    sum += std::exp(std::min(log_probability, 0.0));
    ++n;
  }
  if (n == 0) return std::nullopt;
  return sum / n;
}

class OpenAiTranscriber : public Recogniser {
 public:
  explicit OpenAiTranscriber(const RecogniserOptions& o)
      : model_(o.model),
        client_({.url = o.url,
                 .api_key = o.api_key,
                 .timeout_seconds = o.timeout_seconds,
                 .max_retries = o.max_retries,
                 .concurrency = o.concurrency,
                 .url_flag = "--asr-url",
                 .what = "asr"}) {}

  std::string name() const override { return "openai"; }

  Transcript Transcribe(const Audio& audio) override {
    Stopwatch watch;
    Form form = MultipartForm({{"model", model_}, {"response_format", "json"}}, EncodeWav(audio));
    http::Reply reply;
    try {
      reply = client_.Post("/audio/transcriptions", form.body, form.content_type);
    } catch (const http::RequestFailure& e) {
      throw TranscriptionFailure(std::string("asr: ") + e.what());
    }
    Transcript t = ReadTranscript(reply.body);
    t.ms = watch.ElapsedMs();
    return t;
  }

 private:
  // every failure passes here, so none can carry the key
  TranscriptionFailure Failure(const std::string& reason) const {
    return TranscriptionFailure(client_.Hide("asr: " + reason));
  }

  Transcript ReadTranscript(const std::string& body) const {
    Json reply = Json::parse(body, nullptr, false);
    if (reply.is_discarded()) {
      throw Failure("the server's reply is not JSON: " + http::OneLine(body));
    }
    if (!reply.is_object() || !reply.contains("text") || !reply["text"].is_string()) {
      throw Failure("the server's reply has no text: " + http::OneLine(body));
    }
    Transcript t{.asr = name()};
    t.text = client_.Hide(http::OneLine(reply["text"].get<std::string>(), "", std::string::npos));
    t.confidence = MeanProbability(reply, "logprobs", "logprob");
    if (!t.confidence) t.confidence = MeanProbability(reply, "segments", "avg_logprob");
    return t;
  }

  const std::string model_;
  http::Client client_;
};

}  // namespace

std::unique_ptr<Recogniser> MakeOpenAiTranscriber(const RecogniserOptions& options) {
  if (options.url.empty()) {
    throw InputError(
        "the openai recogniser needs a server URL: give --asr-url URL (or --llm-url, or set "
        "OPENAI_BASE_URL), e.g. http://127.0.0.1:8081/v1");
  }
  if (options.model.empty()) {
    throw InputError("the openai recogniser needs a model name: give --asr-model NAME");
  }
  return std::make_unique<OpenAiTranscriber>(options);
}

}  // namespace i2a::speech
