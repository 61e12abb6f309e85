#include "i2a/llm/offline_writer.h"
#include "i2a/llm/openai_writer.h"
#include "i2a/llm/replay_writer.h"
#include "i2a/llm/writer.h"

namespace i2a::llm {

std::vector<std::string> WriterNames() { return {"offline", "openai", "replay"}; }

std::unique_ptr<ProgramWriter> MakeWriter(const WriterOptions& options) {
  if (options.name == "replay") {
    if (options.replay_file.empty()) throw InputError("planner 'replay' needs --replay FILE");
    return MakeReplayWriter(options);
  }
  std::unique_ptr<ProgramWriter> writer;
  if (options.name == "offline") {
    writer = MakeOfflineWriter();
  } else if (options.name == "openai") {
    writer = MakeOpenAiWriter(options);
  } else {
    throw InputError("unknown program writer '" + options.name +
                     "'; accepted: offline, openai, replay");
  }
  if (!options.cache_file.empty()) {
    writer = MakeCachingWriter(std::move(writer), options.cache_file);
  }
  return writer;
}

}  // namespace i2a::llm
